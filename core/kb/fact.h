#pragma once

#include "expr/value.h"

#include <string>
#include <vector>

namespace yalta::kb {

// A ground relation tuple of the knowledge base, `(holds "bras1" "male")` (control.md §1).
struct Fact {
    std::string relation;
    std::vector<expr::Value> args;

    bool operator==(const Fact &) const = default;
};

// A text that tells facts apart by value and by type ("7" is not 7): the store's key.
std::string factKey(const Fact &fact);
// The fact as the language writes it: (holds "bras1" "male").
std::string factText(const Fact &fact);

} // namespace yalta::kb
