#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Removes rule index of a plan-level sync graph; the graph's declaration stays, even
// empty, since pars still name it.
class RemoveSyncRuleCommand : public PlanCommand {
public:
    RemoveSyncRuleCommand(PlanDocument *document, std::string syncName, std::size_t index);

    void redo() override;
    void undo() override;

private:
    std::string m_syncName;
    std::size_t m_index;
    std::optional<lang::SyncRule> m_rule;
};

} // namespace yalta::editor::commands
