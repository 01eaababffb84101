#pragma once

#include "editor/commands/declaration_ref.h"
#include "lang/program.h"
#include "util/result.h"

#include <string>

namespace yalta::editor {

// Declarations typed by the user, read with the language's own parser (as plan_snippet.h
// reads plan pieces), and declarations shown as the canonical text a file would hold.

// One declaration of that kind, `(condition c1 (at bras1 RDV))`, as a fragment (a
// Program holding it alone). Every comment typed goes with it: those inside or after the
// form stand above it. The error is the parser's message with its place in text, or says
// what the text holds instead of one such declaration.
Result<lang::Program> parseDeclaration(commands::DeclarationKind kind, const std::string &text);

// The declaration's canonical text (the declaration must exist), with its comments or
// without.
std::string declarationText(const lang::Program &program,
                            const commands::DeclarationRef &ref,
                            bool withComments = true);
// The same for a fragment holding the declaration alone (commands::copyDeclarationAt).
std::string fragmentText(lang::Program fragment, commands::DeclarationKind kind, bool withComments);

// A new class with only its kind, and for a composite an empty body, `(seq nothing)`,
// for its tab to show and for the palette to fill.
lang::Program newClassFragment(const std::string &name, lang::ClassKind kind);

} // namespace yalta::editor
