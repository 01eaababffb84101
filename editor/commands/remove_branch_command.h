#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Removes branch index of a par, an alt or a cond (with its guard); the last branch
// stays, so that the construct keeps a meaning.
class RemoveBranchCommand : public PlanCommand {
public:
    RemoveBranchCommand(PlanDocument *document, std::string choiceId, std::size_t index);

    void redo() override;
    void undo() override;

private:
    std::string m_choiceId;
    std::size_t m_index;
    std::optional<lang::Node> m_branch;
    std::optional<lang::Guard> m_guard;
};

} // namespace yalta::editor::commands
