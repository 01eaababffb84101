#include "lang/declarations.h"

#include "lang/program.h"

#include <algorithm>

namespace yalta::lang {

const char *classKindName(ClassKind kind) {
    switch (kind) {
    case ClassKind::Atomic:
        return "atomic";
    case ClassKind::Continuous:
        return "continuous";
    case ClassKind::Composite:
        return "composite";
    }
    return "?";
}

const char *modeName(Mode mode) {
    switch (mode) {
    case Mode::Auto:
        return "auto";
    case Mode::Semi:
        return "semi";
    case Mode::Manual:
        return "manual";
    }
    return "?";
}

const char *clauseKeyword(ClassClause clause) {
    switch (clause) {
    case ClassClause::Kind:
        return "kind";
    case ClassClause::Params:
        return "params";
    case ClassClause::Duration:
        return "duration";
    case ClassClause::Mode:
        return "mode";
    case ClassClause::Primitive:
        return "primitive";
    case ClassClause::Pre:
        return "pre";
    case ClassClause::Effects:
        return "effects";
    case ClassClause::Body:
        return "body";
    case ClassClause::Count:
        break;
    }
    return "?";
}

bool ClassDecl::hasParam(const std::string &param) const {
    return std::any_of(params.begin(), params.end(),
                       [&](const Name &p) { return p.text == param; });
}

namespace {

template<class Decl>
const Decl *findByName(const std::vector<Decl> &decls, const std::string &name) {
    auto it = std::find_if(decls.begin(), decls.end(),
                           [&](const Decl &d) { return d.name.text == name; });
    return it == decls.end() ? nullptr : &*it;
}

} // namespace

const ClassDecl *Program::findClass(const std::string &name) const {
    return findByName(classes, name);
}
const ActionDecl *Program::findAction(const std::string &name) const {
    return findByName(actions, name);
}
const SyncDecl *Program::findSync(const std::string &name) const {
    return findByName(syncs, name);
}

} // namespace yalta::lang
