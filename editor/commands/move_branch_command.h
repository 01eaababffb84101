#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Moves branch `from` of a par, an alt or a cond to place `to` (a cond's guard moves
// with its branch): reordering changes which cond branch is tried first and how the
// diagram reads, never what a par does.
class MoveBranchCommand : public PlanCommand {
public:
    MoveBranchCommand(PlanDocument *document,
                      std::string choiceId,
                      std::size_t from,
                      std::size_t to);

    void redo() override;
    void undo() override;

private:
    void move(std::size_t from, std::size_t to);

    std::string m_choiceId;
    std::size_t m_from;
    std::size_t m_to;
};

} // namespace yalta::editor::commands
