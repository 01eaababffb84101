#pragma once

#include "lang/program.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::editor::commands {

// A plan term and the declarations its nodes may name (language.md §2): the main plan's
// term names the plan's instances and sync graphs; a composite class's body names only
// the class's own (its local actions and syncs). A scope is written as the class's name,
// empty for the main plan, as DeclarationRef and "CLASS:PATH" ids (node_path.h) do.

// The scope of a node id: its class, or empty for the main plan.
std::string scopeOf(const std::string &nodeId);
// The id of the scope's root seq: "0", or "CLASS:0".
std::string rootIdOf(const std::string &scope);

// The composite class of a class scope, or null (the main plan, or no such composite).
const lang::ClassDecl *scopeOwner(const lang::Program &program, const std::string &scope);

// The instances and sync graphs declared in the scope; null when the scope is a class
// that is not composite or does not exist.
const std::vector<lang::ActionDecl> *instancesIn(const lang::Program &program,
                                                 const std::string &scope);
std::vector<lang::ActionDecl> *instancesIn(lang::Program &program, const std::string &scope);
std::vector<lang::SyncDecl> *syncsIn(lang::Program &program, const std::string &scope);
const std::vector<lang::SyncDecl> *syncsIn(const lang::Program &program, const std::string &scope);
const lang::ActionDecl *
findInstance(const lang::Program &program, const std::string &scope, const std::string &name);
const lang::SyncDecl *
findSyncIn(const lang::Program &program, const std::string &scope, const std::string &name);

// The scope's term with the ids the editor gives its nodes: the main plan's body itself,
// or a copy of a class's body numbered from "CLASS:0" (the program's copy is numbered
// from "0", as the parser leaves it). For checks that read ids against a term.
class AddressedTerm {
public:
    AddressedTerm(const lang::Program &program, const std::string &scope);

    // Null when the scope has no term.
    const lang::Node *root() const { return m_root; }

private:
    std::optional<lang::Node> m_copy;
    const lang::Node *m_root = nullptr;
};

} // namespace yalta::editor::commands
