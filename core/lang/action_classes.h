#pragma once

#include "lang/program.h"

#include <string>
#include <string_view>
#include <unordered_map>

namespace yalta::lang {

// The class of each action instance the interpreter names in its signals: `a` for a plan
// instance, `cm.go` for instance go of the body of composite instance cm (semantics.md
// §7), resolved through the composite classes. Paths are resolved once and remembered.
class ActionClasses {
public:
    explicit ActionClasses(const lang::Program &program)
        : m_program(program) {}

    // Null when the path names no instance (a program the checker refused).
    const lang::ClassDecl *classOf(const std::string &path);

private:
    const lang::ClassDecl *resolve(std::string_view path) const;

    const lang::Program &m_program;
    std::unordered_map<std::string, const lang::ClassDecl *> m_known;
};

} // namespace yalta::lang
