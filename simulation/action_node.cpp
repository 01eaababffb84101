#include "simulation/action_node.h"

namespace yalta::simulation {

namespace {

const lang::Node *findAct(const lang::Node &node, const std::string &name) {
    if (node.kind == lang::NodeKind::Act && node.name.text == name)
        return &node;
    for (const lang::Node &child : node.children)
        if (const lang::Node *found = findAct(child, name))
            return found;
    return nullptr;
}

} // namespace

std::optional<std::string> actionNodeId(const lang::Program &program, const std::string &path) {
    if (!program.plan)
        return std::nullopt;
    const lang::Node *act = findAct(program.plan->body, path.substr(0, path.find('.')));
    if (!act)
        return std::nullopt;
    return act->id;
}

} // namespace yalta::simulation
