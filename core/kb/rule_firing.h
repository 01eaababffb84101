#pragma once

#include "expr/value.h"

#include <string>
#include <utility>
#include <vector>

namespace yalta::kb {

// One firing of a rule, for the trace (control.md §2): when, which rule of which action,
// and the values and facts its `when` read as it became true.
struct RuleFiring {
    double time = 0.0;
    std::string rule;
    std::string action; // "" for a plan-wide rule
    std::vector<std::pair<std::string, expr::Value>> values;
    std::vector<std::pair<std::string, bool>> facts;
};

} // namespace yalta::kb
