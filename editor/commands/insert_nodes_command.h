#pragma once

#include "editor/commands/plan_command.h"

#include <vector>

namespace yalta::editor::commands {

// Inserts instructions into a seq of the main plan at an insertion point (the palette's
// drop, a paste). A seq among them gives its instructions: seqs do not nest (fmt).
class InsertNodesCommand : public PlanCommand {
public:
    InsertNodesCommand(PlanDocument *document,
                       std::string seqId,
                       std::size_t index,
                       std::vector<lang::Node> nodes);

    void redo() override;
    void undo() override;

private:
    std::string m_seqId;
    std::size_t m_index;
    std::vector<lang::Node> m_nodes;
};

} // namespace yalta::editor::commands
