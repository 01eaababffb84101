#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Removes rule index of a sync graph of a scope (term_scope.h); the graph's declaration stays, even
// empty, since pars still name it.
class RemoveSyncRuleCommand : public PlanCommand {
public:
    RemoveSyncRuleCommand(PlanDocument *document,
                          std::string syncName,
                          std::size_t index,
                          std::string scope = {});

    void redo() override;
    void undo() override;

private:
    std::string m_syncName;
    std::size_t m_index;
    std::string m_scope;
    std::optional<lang::SyncRule> m_rule;
};

} // namespace yalta::editor::commands
