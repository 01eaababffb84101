#pragma once

#include "exec/interpreter.h"
#include "lang/program.h"
#include "util/result.h"

#include <optional>

namespace yalta::exec {

// The online modification (semantics.md §9) that turns the running plan into an edited
// copy of it, as an editor produces one: the smallest subtree of the plan term holding
// every difference, replaced whole by its edited version. Nothing when the terms are the
// same. Refused when the declarations differ: an online edit changes the term only.
// Positions, ids and comments are not differences.
Result<std::optional<PlanEdit>> planEditBetween(const lang::Program &running,
                                                const lang::Program &edited);

} // namespace yalta::exec
