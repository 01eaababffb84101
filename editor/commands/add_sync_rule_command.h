#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Adds a `before` or `with` rule to a plan-level sync graph at index, declaring the
// graph first when there is none of that name (the par must then name it, which
// SetNodeNameCommand does).
class AddSyncRuleCommand : public PlanCommand {
public:
    AddSyncRuleCommand(PlanDocument *document,
                       std::string syncName,
                       std::size_t index,
                       lang::SyncRule rule);

    void redo() override;
    void undo() override;

private:
    std::string m_syncName;
    std::size_t m_index;
    lang::SyncRule m_rule;
    bool m_declared = false; // the graph was declared by this command
};

} // namespace yalta::editor::commands
