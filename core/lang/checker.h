#pragma once

#include "lang/diagnostic.h"
#include "lang/program.h"

namespace yalta::lang {

struct CheckOptions {
    // Unused-declaration warnings rest on the whole file having been read: after a
    // syntax error the use may sit in the part that could not be, so they are left out.
    bool warnUnused = true;
};

// The static checks of language.md §5 over a parsed program: unknown and duplicate
// names, kinds and parameters, recursion, synchronisation rules and deadlocks, and the
// warnings. Reports every finding, in file order.
Diagnostics check(const Program &program, CheckOptions options = {});

} // namespace yalta::lang
