#pragma once

#include "editor/commands/declaration_ref.h"
#include "lang/program.h"
#include "util/result.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::editor::commands {

// The declarations of a program seen by kind and name, for the declaration commands and
// the panels that must say why an edit is refused before they push it. Plain functions
// over lang::Program: no Qt.
//
// A declaration travels as a fragment: a Program that holds that one declaration and
// nothing else, the shape the parser gives a declaration typed as text.

// A declared-name symbol (language.md §1): a letter or '_', then letters, digits, '_'
// or '-'.
bool isDeclaredName(const std::string &name);

// The names declared in that kind and scope, in file order.
std::vector<std::string>
declarationNames(const lang::Program &program, DeclarationKind kind, const std::string &scope);
std::optional<std::size_t> declarationIndex(const lang::Program &program,
                                            const DeclarationRef &ref);

// The name of the fragment's one declaration of this kind; empty when it has none.
std::string fragmentName(const lang::Program &fragment, DeclarationKind kind);
// A fragment holding a copy of the declaration (which must exist).
lang::Program copyDeclaration(const lang::Program &program, const DeclarationRef &ref);
// The same for the declaration at index of that kind's list in scope (which must exist):
// for a walk over the list, which would otherwise search it once per name.
lang::Program copyDeclarationAt(const lang::Program &program,
                                DeclarationKind kind,
                                const std::string &scope,
                                std::size_t index);
// Removes the declaration (which must exist) and returns it as a fragment.
lang::Program takeDeclaration(lang::Program &program, const DeclarationRef &ref);
// Puts the fragment's declaration of that kind at index of the scope's list.
void putDeclaration(lang::Program &program,
                    DeclarationKind kind,
                    const std::string &scope,
                    std::size_t index,
                    lang::Program fragment);

// Why the edit cannot be made, or success. A scope must be a composite class; a new
// name must be a declared-name symbol (language.md §1) not yet used in its namespace.
Status canAdd(const lang::Program &program,
              DeclarationKind kind,
              const std::string &scope,
              const std::string &name);
Status canRemove(const lang::Program &program, const DeclarationRef &ref);
Status canRename(const lang::Program &program, const DeclarationRef &ref, const std::string &name);

// Where the declaration is used, said for a person ("the action chercher_male"), or none.
std::optional<std::string> firstUse(const lang::Program &program, const DeclarationRef &ref);
// Renames the declaration and every use of it.
void renameDeclaration(lang::Program &program, const DeclarationRef &ref, const std::string &name);

} // namespace yalta::editor::commands
