#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Adds a branch to a par, an alt or a cond at index. A cond's branch comes with its
// guard; a branch that is not a seq is wrapped in one (language.md §3).
class AddBranchCommand : public PlanCommand {
public:
    AddBranchCommand(PlanDocument *document,
                     std::string choiceId,
                     std::size_t index,
                     lang::Node branch,
                     std::optional<lang::Guard> guard = std::nullopt);

    void redo() override;
    void undo() override;

private:
    std::string m_choiceId;
    std::size_t m_index;
    lang::Node m_branch;
    std::optional<lang::Guard> m_guard;
};

} // namespace yalta::editor::commands
