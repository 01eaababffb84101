#pragma once

#include "editor/commands/declaration_ref.h"
#include "lang/program.h"

namespace yalta::editor::commands {

// The comments of a declaration travelling as a fragment (declaration_table.h): those
// above it and, for a class, those inside it (above its clauses, rules, local instances
// and sync graphs, in its body, before its closing parenthesis). Plain functions over
// lang::Program: no Qt.

// Whether the fragment's declaration of that kind carries a comment anywhere.
bool carriesComments(const lang::Program &fragment, DeclarationKind kind);

// Gives the declaration of `to` the comments of the declaration of `from` (both fragments
// of that kind), for a replacement typed without comments: a class's clauses, rules,
// local instances and sync graphs get theirs where `to` still has them (by name for the
// named ones), its body's nodes where the two bodies have the same shape; the comments
// of a clause `to` lacks go before the class's closing parenthesis.
void copyComments(const lang::Program &from, lang::Program &to, DeclarationKind kind);

// Moves the fragment's trailing comments (those typed inside a one-line form or after it,
// which the parser keeps for the end of the file) above its declaration, so that they
// travel with it.
void attachTrailingComments(lang::Program &fragment, DeclarationKind kind);

// The fragment without any comment: what a list shows on one line.
void dropComments(lang::Program &fragment, DeclarationKind kind);

// Moves the comments of the class's clauses it no longer has before its closing
// parenthesis, where the printer keeps them.
void keepCommentsOfMissingClauses(lang::ClassDecl &cls);

} // namespace yalta::editor::commands
