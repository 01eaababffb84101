#pragma once

#include "editor/commands/insertion_target.h"
#include "editor/commands/plan_command.h"
#include "util/result.h"

#include <optional>

namespace yalta::editor::commands {

// Moves one instruction (its whole subtree) of the main plan to a drop target, as one
// step: dragging a node onto an insertion point, Alt+Up and Alt+Down. The moved nodes
// take the path ids of their new place (semantics.md §7). Sync rules name actions, not
// places, so they stay as they are; a move that would take an action out of the par
// whose rule names it, or let a par's rules deadlock, is refused (docs/decisions.md).
class MoveNodeCommand : public PlanCommand {
public:
    MoveNodeCommand(PlanDocument *document, std::string nodeId, InsertionTarget target);

    // Why the move cannot be made (checkMove()'s reasons, the sync rule it would break,
    // the deadlock it would make); a refused command does nothing and is dropped by the undo stack.
    static Status
    check(const lang::Program &program, const std::string &nodeId, const InsertionTarget &target);

    // The id the node has after the move (valid once redone).
    const std::string &movedId() const { return m_movedId; }

    void redo() override;
    void undo() override;

private:
    std::string m_nodeId;
    InsertionTarget m_target;
    std::string m_scopeId;              // the deepest node holding both places
    std::optional<lang::Node> m_before; // that node before the first redo
    std::string m_movedId;
};

} // namespace yalta::editor::commands
