#pragma once

#include "exec/value.h"

#include <map>
#include <string>

namespace yalta::kb {

using Attributes = std::map<std::string, exec::Value>;

// A class of the object store: its parent (single inheritance, "" for a root) and the
// default values its instances inherit.
struct ClassDef {
    std::string name;
    std::string parent;
    Attributes defaults;

    bool operator==(const ClassDef &) const = default;
};

} // namespace yalta::kb
