#pragma once

#include "lang/diagnostic.h"
#include "lang/program.h"

namespace yalta::lang {

// The static checks of language.md §5 over a parsed program: unknown and duplicate
// names, kinds and parameters, recursion, synchronisation rules and deadlocks, and the
// warnings. Reports every finding, in file order.
Diagnostics check(const Program &program);

} // namespace yalta::lang
