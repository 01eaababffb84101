#pragma once

#include "expr/value.h"

#include <functional>
#include <map>
#include <string>

namespace yalta::kb {

// Ordered by name (files are written in that order); transparent, so that a path's part
// can be looked up without copying it.
using Attributes = std::map<std::string, expr::Value, std::less<>>;

// A class of the object store: its parent (single inheritance, "" for a root) and the
// default values its instances inherit.
struct ClassDef {
    std::string name;
    std::string parent;
    Attributes defaults;

    bool operator==(const ClassDef &) const = default;
};

} // namespace yalta::kb
