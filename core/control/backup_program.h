#pragma once

#include "lang/program.h"
#include "util/result.h"

#include <memory>
#include <string>

namespace yalta::control {

// The plan a `(backup ACTION)` effect launches (language.md §4, control.md §2): the main
// program's declarations with, as its plan, the composite instance ACTION alone,
// `(plan backup-ACTION (seq (act ActComp ACTION)))`. Its own interpreter runs it beside the
// main plan; its actions keep their instance paths (ACTION.go). Refused when ACTION is not
// a composite instance of the program.
Result<std::shared_ptr<lang::Program>> backupProgram(const lang::Program &main,
                                                     const std::string &action);

} // namespace yalta::control
