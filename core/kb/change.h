#pragma once

#include "expr/value.h"

#include <string>

namespace yalta::kb {

enum class ChangeKind {
    DefineClass,   // subject: the class
    DestroyClass,  // subject: the class
    CreateObject,  // subject: the object; after: its class
    DestroyObject, // subject: the object; before: its class
    SetValue,      // subject: the path (`battery`, `bras1.position`)
    SetContainer,  // subject: the object; before/after: the container's name ("" for none)
    AddFact,       // subject: the fact's text
    DelFact,       // subject: the fact's text
};

// One change of the knowledge base, kept in its history with the simulated time at which
// it happened (control.md §1), and sent to its observers.
struct Change {
    double time = 0.0;
    ChangeKind kind = ChangeKind::SetValue;
    std::string subject;
    expr::Value before;
    expr::Value after;

    bool operator==(const Change &) const = default;
};

const char *changeKindName(ChangeKind kind);

} // namespace yalta::kb
