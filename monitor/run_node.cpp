#include "monitor/run_node.h"

#include <charconv>
#include <string_view>

namespace yalta::monitor {

namespace {

// The node of a local path ("0", "0.2.1") below the root of a term, walked by the child
// indexes the path spells (the root is "0").
const lang::Node *nodeAtPath(const lang::Node &root, std::string_view path) {
    if (path.substr(0, 1) != "0")
        return nullptr;
    path.remove_prefix(1);
    const lang::Node *node = &root;
    while (!path.empty()) {
        if (path.front() != '.')
            return nullptr;
        path.remove_prefix(1);
        std::size_t index = 0;
        auto [end, error] = std::from_chars(path.data(), path.data() + path.size(), index);
        if (error != std::errc() || index >= node->children.size())
            return nullptr;
        path.remove_prefix(static_cast<std::size_t>(end - path.data()));
        node = &node->children[index];
    }
    return node;
}

const lang::ActionDecl *
actionIn(const lang::Program &program, const lang::ClassDecl *owner, const std::string &name) {
    if (!owner)
        return program.findAction(name);
    for (const lang::ActionDecl &action : owner->actions)
        if (action.name.text == name)
            return &action;
    return nullptr;
}

} // namespace

const lang::ClassDecl *compositeClassOf(const lang::Program &program, const RunNode &node) {
    if (!node.node || node.node->kind != lang::NodeKind::Act
        || node.node->actType != lang::ActType::Comp)
        return nullptr;
    const lang::ActionDecl *action = actionIn(program, node.owner, node.node->name.text);
    const lang::ClassDecl *cls = action ? program.findClass(action->className.text) : nullptr;
    return cls && cls->body ? cls : nullptr;
}

const lang::ClassDecl *backupClassOf(const lang::Program &program, const std::string &runId) {
    const std::size_t slash = runId.find('/');
    if (slash == std::string::npos || runId.compare(slash, std::string::npos, "/0.0") != 0)
        return nullptr;
    const lang::ActionDecl *action = program.findAction(runId.substr(0, slash));
    const lang::ClassDecl *cls = action ? program.findClass(action->className.text) : nullptr;
    return cls && cls->body ? cls : nullptr;
}

RunNode findRunNode(const lang::Program &program, const std::string &runId) {
    if (!program.plan)
        return {};
    RunNode found;
    const lang::Node *root = &program.plan->body;
    std::string_view rest = runId;
    // A backup plan's ids (control.md §2): "NAME/0.0" is its composite act, and
    // "NAME/0.0:..." a node of NAME's body.
    if (std::size_t slash = rest.find('/'); slash != std::string_view::npos) {
        const lang::ClassDecl *cls = backupClassOf(program, runId.substr(0, slash + 4));
        rest.remove_prefix(slash + 1);
        if (!cls || rest.substr(0, 4) != "0.0:")
            return {};
        found.owner = cls;
        root = &*cls->body;
        rest.remove_prefix(4);
    }
    for (;;) {
        std::size_t colon = rest.find(':');
        found.localId = std::string(rest.substr(0, colon));
        found.node = nodeAtPath(*root, found.localId);
        if (colon == std::string_view::npos || !found.node)
            return found;
        const lang::ClassDecl *cls = compositeClassOf(program, found);
        if (!cls)
            return {};
        found.owner = cls;
        root = &*cls->body;
        rest.remove_prefix(colon + 1);
    }
}

} // namespace yalta::monitor
