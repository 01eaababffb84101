#include "editor/commands/node_path.h"

#include <charconv>

namespace yalta::editor::commands {

const lang::Node *findNode(const lang::Node &root, const std::string &id) {
    if (id.empty() || id.compare(0, root.id.size(), root.id) != 0)
        return nullptr;
    const lang::Node *node = &root;
    std::size_t at = root.id.size();
    while (at < id.size()) {
        if (id[at] != '.')
            return nullptr;
        ++at;
        std::size_t index = 0;
        const auto [end, error] = std::from_chars(id.data() + at, id.data() + id.size(), index);
        if (error != std::errc() || end == id.data() + at || index >= node->children.size())
            return nullptr;
        node = &node->children[index];
        at = static_cast<std::size_t>(end - id.data());
    }
    return node;
}

lang::Node *findNode(lang::Node &root, const std::string &id) {
    return const_cast<lang::Node *>(findNode(static_cast<const lang::Node &>(root), id));
}

TermAddress splitAddress(const std::string &id) {
    const std::size_t colon = id.find(':');
    if (colon == std::string::npos)
        return TermAddress{{}, id};
    return TermAddress{id.substr(0, colon), id.substr(colon + 1)};
}

std::string bodyNodeId(const std::string &className, const std::string &path) {
    return className + ':' + path;
}

const lang::Node *findTermNode(const lang::Program &program, const std::string &id) {
    const TermAddress address = splitAddress(id);
    if (address.className.empty())
        return program.plan ? findNode(program.plan->body, address.path) : nullptr;
    const lang::ClassDecl *owner = program.findClass(address.className);
    return owner && owner->body ? findNode(*owner->body, address.path) : nullptr;
}

lang::Node *findTermNode(lang::Program &program, const std::string &id) {
    return const_cast<lang::Node *>(findTermNode(static_cast<const lang::Program &>(program), id));
}

std::optional<ChildPlace> placeOf(const std::string &id) {
    const std::size_t dot = id.rfind('.');
    if (dot == std::string::npos || dot + 1 == id.size())
        return std::nullopt;
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(id.data() + dot + 1, id.data() + id.size(), index);
    if (error != std::errc() || end != id.data() + id.size())
        return std::nullopt;
    return ChildPlace{id.substr(0, dot), index};
}

} // namespace yalta::editor::commands
