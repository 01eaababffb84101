#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Deletes an instruction (and its subtree) from its seq. The last instruction of a seq
// gives way to `nothing`, since a seq is never empty (language.md §3). Branches are
// removed by RemoveBranchCommand.
class DeleteNodeCommand : public PlanCommand {
public:
    DeleteNodeCommand(PlanDocument *document, std::string nodeId);

    void redo() override;
    void undo() override;

private:
    std::string m_nodeId;
    std::string m_seqId;
    std::size_t m_index = 0;
    std::optional<lang::Node> m_removed;
    bool m_leftNothing = false;
};

} // namespace yalta::editor::commands
