#pragma once

#include "lang/declarations.h"

#include <optional>
#include <string>

namespace yalta::sim {

// Which point of an action's (duration MIN MAX) the simulation gives it (cli.md
// `--durations`): the middle by default, or either bound.
enum class DurationMode { Min, Mid, Max };

std::optional<DurationMode> durationModeFromName(const std::string &name);
const char *durationModeName(DurationMode mode);

// The simulated duration of an action of class c: 0 without a duration clause. An
// unbounded maximum (`inf`) is never reached: such an action takes its minimum in every
// mode, as the world's nominal duration does.
double simulatedDuration(const lang::ClassDecl &c, DurationMode mode);
// Whether the two bounds give different durations (the search has a choice to make).
bool hasDurationChoice(const lang::ClassDecl &c);

} // namespace yalta::sim
