#pragma once

#include "lang/plan_node.h"
#include "lang/program.h"

#include <optional>
#include <string>

namespace yalta::editor::commands {

// Stable ids (semantics.md §7) are paths: "0.2.1" is child 1 of child 2 of the root "0".
// These read them against a term; they know nothing of Qt.

// The node of root's term with this id, or null.
lang::Node *findNode(lang::Node &root, const std::string &id);
const lang::Node *findNode(const lang::Node &root, const std::string &id);

// A node of a composite class's body is addressed as "CLASS:PATH", "chercher:0.1": the
// path as the parser numbers the body, after the class's name (declared names hold no
// ':'). An id without a class is a node of the main plan.
struct TermAddress {
    std::string className; // empty: the main plan
    std::string path;
};
TermAddress splitAddress(const std::string &id);
// The address of a body node: "CLASS:" + path.
std::string bodyNodeId(const std::string &className, const std::string &path);

// The node with this id (plain or class-scoped) in the program, or null.
lang::Node *findTermNode(lang::Program &program, const std::string &id);
const lang::Node *findTermNode(const lang::Program &program, const std::string &id);

// The parent's id and the node's index in it: "0.2.1" -> ("0.2", 1). None for the root
// or an id that is no path.
struct ChildPlace {
    std::string parentId;
    std::size_t index = 0;
};
std::optional<ChildPlace> placeOf(const std::string &id);

} // namespace yalta::editor::commands
