#include "sim/alternative_branches.h"

namespace yalta::sim {

namespace {

const lang::Node *findAlt(const lang::Node &node, const std::string &number) {
    if (node.kind == lang::NodeKind::Alt && node.name.text == number)
        return &node;
    for (const lang::Node &child : node.children)
        if (const lang::Node *found = findAlt(child, number))
            return found;
    return nullptr;
}

} // namespace

int alternativeBranches(const lang::Program &program,
                        lang::ActionClasses &classes,
                        const std::string &name) {
    std::size_t dot = name.rfind('.');
    const lang::Node *body = nullptr;
    if (dot == std::string::npos) {
        if (program.plan)
            body = &program.plan->body;
    } else if (const lang::ClassDecl *c = classes.classOf(name.substr(0, dot))) {
        if (c->body)
            body = &*c->body;
    }
    if (!body)
        return 0;
    const lang::Node *alt = findAlt(*body, dot == std::string::npos ? name : name.substr(dot + 1));
    return alt ? static_cast<int>(alt->children.size()) : 0;
}

} // namespace yalta::sim
