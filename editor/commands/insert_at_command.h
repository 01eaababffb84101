#pragma once

#include "editor/commands/insertion_target.h"
#include "editor/commands/plan_command.h"

#include <optional>
#include <vector>

namespace yalta::editor::commands {

// Inserts instructions at a drop target of the main plan: into a seq, in place of a
// body's `nothing`, or as a new branch (a cond's with newBranchGuard()). Undo puts the
// container back as it was.
class InsertAtCommand : public PlanCommand {
public:
    InsertAtCommand(PlanDocument *document,
                    InsertionTarget target,
                    std::vector<lang::Node> instructions);

    void redo() override;
    void undo() override;

private:
    InsertionTarget m_target;
    std::vector<lang::Node> m_instructions;
    std::optional<lang::Node> m_before; // the container before the first redo
};

} // namespace yalta::editor::commands
