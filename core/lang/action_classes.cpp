#include "lang/action_classes.h"

namespace yalta::lang {

const lang::ClassDecl *ActionClasses::classOf(const std::string &path) {
    auto it = m_known.find(path);
    if (it == m_known.end())
        it = m_known.emplace(path, resolve(path)).first;
    return it->second;
}

const lang::ClassDecl *ActionClasses::resolve(std::string_view path) const {
    const std::vector<lang::ActionDecl> *scope = &m_program.actions;
    const lang::ClassDecl *cls = nullptr;
    while (!path.empty()) {
        std::size_t dot = path.find('.');
        std::string_view name = path.substr(0, dot);
        const lang::ActionDecl *decl = nullptr;
        for (const lang::ActionDecl &a : *scope)
            if (a.name.text == name)
                decl = &a;
        if (!decl)
            return nullptr;
        cls = m_program.findClass(decl->className.text);
        if (!cls)
            return nullptr;
        scope = &cls->actions;
        path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    }
    return cls;
}

} // namespace yalta::lang
