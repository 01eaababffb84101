#pragma once

#include <string>

namespace yalta::editor::commands {

// The declarations the panels list and edit, each kind in its own namespace
// (language.md §2). Instances and sync graphs live in a scope: the plan's, or a composite
// class's. Rule is a plan-wide rule (a class's rules are edited with the class).
enum class DeclarationKind { Relation, Event, Condition, Class, Instance, Sync, Rule };

// One declaration, named the way commands name things: by kind, scope and name, never by
// pointer. scope is a composite class's name for its local instances and sync graphs,
// empty otherwise.
struct DeclarationRef {
    DeclarationKind kind = DeclarationKind::Relation;
    std::string scope;
    std::string name;

    bool operator==(const DeclarationRef &other) const = default;
};

// "relation", "event", ...: the keyword of the declaration's form.
const char *declarationKeyword(DeclarationKind kind);

} // namespace yalta::editor::commands
