#include "editor/commands/term_scope.h"

#include "editor/commands/node_path.h"

#include <algorithm>

namespace yalta::editor::commands {

namespace {

// Written once for const and mutable programs.
template<class P>
auto compositeNamed(P &program, const std::string &name) -> decltype(&program.classes.front()) {
    for (auto &cls : program.classes)
        if (cls.name.text == name && cls.kind == lang::ClassKind::Composite)
            return &cls;
    return nullptr;
}

template<class P>
auto scopeInstances(P &program, const std::string &scope) -> decltype(&program.actions) {
    if (scope.empty())
        return &program.actions;
    auto *owner = compositeNamed(program, scope);
    return owner ? &owner->actions : nullptr;
}

template<class P>
auto scopeSyncs(P &program, const std::string &scope) -> decltype(&program.syncs) {
    if (scope.empty())
        return &program.syncs;
    auto *owner = compositeNamed(program, scope);
    return owner ? &owner->syncs : nullptr;
}

template<class Decls>
auto findNamed(Decls *decls, const std::string &name) -> decltype(&decls->front()) {
    if (!decls)
        return nullptr;
    const auto it = std::find_if(decls->begin(), decls->end(),
                                 [&name](const auto &decl) { return decl.name.text == name; });
    return it == decls->end() ? nullptr : &*it;
}

} // namespace

std::string scopeOf(const std::string &nodeId) {
    return splitAddress(nodeId).className;
}

std::string rootIdOf(const std::string &scope) {
    return scope.empty() ? std::string("0") : bodyNodeId(scope, "0");
}

const lang::ClassDecl *scopeOwner(const lang::Program &program, const std::string &scope) {
    return scope.empty() ? nullptr : compositeNamed(program, scope);
}

std::vector<lang::ActionDecl> *instancesIn(lang::Program &program, const std::string &scope) {
    return scopeInstances(program, scope);
}

const std::vector<lang::ActionDecl> *instancesIn(const lang::Program &program,
                                                 const std::string &scope) {
    return scopeInstances(program, scope);
}

std::vector<lang::SyncDecl> *syncsIn(lang::Program &program, const std::string &scope) {
    return scopeSyncs(program, scope);
}

const std::vector<lang::SyncDecl> *syncsIn(const lang::Program &program, const std::string &scope) {
    return scopeSyncs(program, scope);
}

const lang::ActionDecl *
findInstance(const lang::Program &program, const std::string &scope, const std::string &name) {
    return findNamed(scopeInstances(program, scope), name);
}

const lang::SyncDecl *
findSyncIn(const lang::Program &program, const std::string &scope, const std::string &name) {
    return findNamed(scopeSyncs(program, scope), name);
}

AddressedTerm::AddressedTerm(const lang::Program &program, const std::string &scope) {
    if (scope.empty()) {
        m_root = program.plan ? &program.plan->body : nullptr;
        return;
    }
    const lang::ClassDecl *owner = scopeOwner(program, scope);
    if (!owner || !owner->body)
        return;
    m_copy = *owner->body;
    lang::assignIds(*m_copy, rootIdOf(scope));
    m_root = &*m_copy;
}

} // namespace yalta::editor::commands
