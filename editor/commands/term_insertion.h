#pragma once

#include "editor/commands/insertion_target.h"
#include "lang/plan_node.h"
#include "lang/program.h"

#include <optional>
#include <vector>

namespace yalta::editor::commands {

// Insertion of instructions at an InsertionTarget of a term whose ids are current. Plain
// data, no Qt: the commands that insert and move call it inside their edit.

// Where what is inserted "after the selection" goes (the palette's insertion, paste): at
// the end of the selected seq, after the selected instruction, and with nothing selected
// (an empty id) at the end of the term whose root is rootId. None when that root is not
// in the program.
std::optional<InsertionTarget> insertionAfter(const lang::Program &program,
                                              const std::string &rootId,
                                              const std::string &selectedId);

// Whether the target names a place of root's term that exists and has the kind it says.
bool targetExists(const lang::Node &root, const InsertionTarget &target);

// The guard of a cond branch made by a drop: the first declared condition, for the user
// to change in the properties (otherwise `T` when none is declared).
lang::Guard newBranchGuard(const lang::Program &program);

// Inserts the instructions (a seq among them gives its own: seqs do not nest) at the
// target, which must exist. A new cond branch gets guard (otherwise when none is given).
void insertAt(lang::Node &root,
              const InsertionTarget &target,
              std::vector<lang::Node> instructions,
              const std::optional<lang::Guard> &guard);

} // namespace yalta::editor::commands
