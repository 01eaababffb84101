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
