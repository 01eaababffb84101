#pragma once

#include "kb/class_def.h"

#include <string>
#include <vector>

namespace yalta::kb {

// An instance of the object store: its class, its own attribute values (the class's
// defaults fill the rest), and its place in the containment hierarchy.
struct ObjectDef {
    std::string name;
    std::string className;
    Attributes values;
    std::vector<std::string> contains; // in the order they were put in
    std::string container;             // "" at the top

    bool operator==(const ObjectDef &) const = default;
};

} // namespace yalta::kb
