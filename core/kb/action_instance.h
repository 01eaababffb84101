#pragma once

#include "expr/value.h"

#include <string>

namespace yalta::kb {

// An action instance as the interpreter names it in Qact: its instance path (`cm.go`), its
// class, and the values of its actual parameters for this attempt.
struct ActionInstance {
    std::string path;
    std::string className;
    expr::Params params;
};

} // namespace yalta::kb
