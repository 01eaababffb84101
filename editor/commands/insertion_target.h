#pragma once

#include <cstddef>
#include <string>

namespace yalta::editor::commands {

// Where a drop or a keyboard insertion puts new instructions, named by stable ids so
// that it survives a relayout (gui.md §2's drop targets, without their geometry).
struct InsertionTarget {
    enum class Kind {
        Instruction, // into the seq containerId, before its instruction index (or at its end)
        Body,        // the seq containerId holds only `nothing`: the instructions replace it
        Branch,      // a new branch of the par, cond or alt containerId, at index
    };
    Kind kind = Kind::Instruction;
    std::string containerId;
    std::size_t index = 0;

    bool operator==(const InsertionTarget &other) const = default;
};

} // namespace yalta::editor::commands
