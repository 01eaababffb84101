#pragma once

#include "lang/expr.h"
#include "lang/plan_node.h"
#include "util/result.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::editor {

// Pieces of plan text typed or pasted by the user, read with the language's own parser:
// the piece is set in a minimal program and taken out again, so that the editor reads
// exactly what a file would say.

// Instructions, as the clipboard carries them: `(act ActAtom a)`, or several, or a
// `(seq ...)` whose instructions are taken; else why not (the first diagnostic, placed in
// the text's own lines). parseInstructions: none unless the text parses cleanly.
Result<std::vector<lang::Node>> readInstructions(const std::string &text);
std::optional<std::vector<lang::Node>> parseInstructions(const std::string &text);

// One expression (language.md §4), as for an actual parameter. None unless it parses.
std::optional<lang::Expr> parseExpression(const std::string &text);

// An expression in canonical form, on one line: what a parameter field shows.
std::string printExpression(const lang::Expr &expr);

} // namespace yalta::editor
