#pragma once

#include "lang/plan_node.h"

namespace yalta::editor {

// Whether the canonical text of an edited plan-term node, read back where it stands (a
// child of `parent`, or the plan's body when parent is null), gives the node itself: the
// reader finds no error in it, wraps no branch of it in a seq, flattens no seq of it into
// its parent, and the file's nesting stays within the reader's limit. depth is the node's
// depth in the term (the root's 0). When it holds, reading the printed program again
// would give back the program as it is, the rest of it having been read before, so the
// document can skip that reading (PlanDocument::applyEdit). Costs one reading of the
// node's own text.
bool readsBackAsItself(const lang::Node &node, const lang::Node *parent, int depth);

} // namespace yalta::editor
