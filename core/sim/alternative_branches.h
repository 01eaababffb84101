#pragma once

#include "lang/action_classes.h"
#include "lang/program.h"

#include <string>

namespace yalta::sim {

// How many branches the alternative a Qalt names has: `7` in the plan's body, `cm.7` in
// the body of composite instance cm (semantics.md §2). 0 when no alternative has that name.
int alternativeBranches(const lang::Program &program,
                        lang::ActionClasses &classes,
                        const std::string &name);

} // namespace yalta::sim
