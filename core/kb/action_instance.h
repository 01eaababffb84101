#pragma once

#include "exec/value.h"

#include <string>

namespace yalta::kb {

// An action instance as the interpreter names it in Qact: its instance path (`cm.go`), its
// class, and the values of its actual parameters for this attempt.
struct ActionInstance {
    std::string path;
    std::string className;
    exec::Params params;
};

} // namespace yalta::kb
