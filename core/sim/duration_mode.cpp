#include "sim/duration_mode.h"

#include <cmath>

namespace yalta::sim {

std::optional<DurationMode> durationModeFromName(const std::string &name) {
    if (name == "min")
        return DurationMode::Min;
    if (name == "mid")
        return DurationMode::Mid;
    if (name == "max")
        return DurationMode::Max;
    return std::nullopt;
}

const char *durationModeName(DurationMode mode) {
    switch (mode) {
    case DurationMode::Min:
        return "min";
    case DurationMode::Mid:
        return "mid";
    case DurationMode::Max:
        return "max";
    }
    return "?";
}

double simulatedDuration(const lang::ClassDecl &c, DurationMode mode) {
    if (!c.duration)
        return 0.0;
    const lang::Duration &d = *c.duration;
    if (std::isinf(d.max))
        return d.min;
    switch (mode) {
    case DurationMode::Min:
        return d.min;
    case DurationMode::Mid:
        return (d.min + d.max) / 2.0;
    case DurationMode::Max:
        return d.max;
    }
    return d.min;
}

bool hasDurationChoice(const lang::ClassDecl &c) {
    return simulatedDuration(c, DurationMode::Min) != simulatedDuration(c, DurationMode::Max);
}

} // namespace yalta::sim
