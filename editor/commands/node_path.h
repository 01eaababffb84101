#pragma once

#include "lang/plan_node.h"

#include <optional>
#include <string>

namespace yalta::editor::commands {

// Stable ids (semantics.md §7) are paths: "0.2.1" is child 1 of child 2 of the root "0".
// These read them against a term; they know nothing of Qt.

// The node of root's term with this id, or null.
lang::Node *findNode(lang::Node &root, const std::string &id);
const lang::Node *findNode(const lang::Node &root, const std::string &id);

// The parent's id and the node's index in it: "0.2.1" -> ("0.2", 1). None for the root
// or an id that is no path.
struct ChildPlace {
    std::string parentId;
    std::size_t index = 0;
};
std::optional<ChildPlace> placeOf(const std::string &id);

} // namespace yalta::editor::commands
