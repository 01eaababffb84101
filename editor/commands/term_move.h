#pragma once

#include "editor/commands/insertion_target.h"
#include "lang/plan_node.h"
#include "util/result.h"

#include <optional>
#include <string>

namespace yalta::editor::commands {

// Moving one instruction (a subtree) of a term to an insertion target, as plain data.
// Ids are those of the term before the move; after it the caller gives the term its
// path ids again (semantics.md §7), so the moved subtree takes the ids of its new place.

// Why the move cannot be made: the node is not an instruction of a seq, the target
// does not exist, lies in the node itself, or is where the node already stands.
Status checkMove(const lang::Node &root, const std::string &nodeId, const InsertionTarget &target);

// The move checkMove() accepts. The seq the node leaves keeps `nothing` when it held only
// that node; a new cond branch gets guard. Returns the node's id at its new place.
std::string applyMove(lang::Node &root,
                      const std::string &nodeId,
                      const InsertionTarget &target,
                      const std::optional<lang::Guard> &guard);

// The id of the deepest node both ids lie in (a path prefix of both).
std::string commonAncestor(const std::string &a, const std::string &b);

} // namespace yalta::editor::commands
