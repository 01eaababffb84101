#pragma once

#include "lang/plan_node.h"
#include "lang/program.h"

#include <string>

namespace yalta::lang {

// The canonical text of language.md §6: declarations in kind order, two-space indents,
// lists on one line when they fit in 100 columns, comments kept above their form.
// print(parse(print(p))) == print(p).
std::string print(const Program &program);

// The same text, and while printing it sets the places of every plan-term node (the main
// plan's and the class bodies'), of their names and of their guards and guard names to
// where they stand in it: the places parse(print(program)) would give them, without
// reading the text again (issue 15, item 4). Other places are left as they are.
std::string printPlacingTerms(Program &program);

// One plan-term node (and its subtree) in canonical form, without a final newline: what
// the editor puts on the clipboard.
std::string printNode(const Node &node);

// One expression in canonical form, on one line when it fits: what the inference engine
// names a failing precondition by.
std::string printExpr(const Expr &expr);

} // namespace yalta::lang
