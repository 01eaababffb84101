#pragma once

#include "lang/declarations.h"
#include "util/result.h"

#include <string>

namespace yalta::editor {

// The fields of a class that the class library edits one at a time (language.md §2).
enum class ClassField { Kind, Params, Duration, Mode, Primitive, Pre, Rules, Effects };

// What the field shows, on one line: the clause's content without its keyword
// ("effecteur ou mode", "0.5 20", "move (effector effecteur) (target ou)"), or for Rules
// the `(rule ...)` forms. Empty when the class has no such clause.
std::string classFieldText(const lang::ClassDecl &cls, ClassField field);

// The class with that field read from text, with the language's parser, as a file would
// say it; empty text removes the clause (a kind is required). The error is the parser's
// message, or says that the text holds more than the field. Turning a class composite
// gives it an empty body if it has none. Comments: a comment typed in the text
// replaces the clause's; without one the clause keeps its comments, and those of a
// removed clause move before the class's closing parenthesis.
Result<lang::ClassDecl>
withClassField(const lang::ClassDecl &cls, ClassField field, const std::string &text);

} // namespace yalta::editor
