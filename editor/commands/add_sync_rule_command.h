#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Adds a `before` or `with` rule at index to a sync graph of a scope (term_scope.h: the
// plan, or a composite class for its local graphs), declaring the
// graph first when there is none of that name (the par must then name it, which
// SetNodeNameCommand does).
class AddSyncRuleCommand : public PlanCommand {
public:
    AddSyncRuleCommand(PlanDocument *document,
                       std::string syncName,
                       std::size_t index,
                       lang::SyncRule rule,
                       std::string scope = {});

    void redo() override;
    void undo() override;

private:
    std::string m_syncName;
    std::size_t m_index;
    lang::SyncRule m_rule;
    std::string m_scope;
    bool m_declared = false; // the graph was declared by this command
};

} // namespace yalta::editor::commands
