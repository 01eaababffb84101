#pragma once

#include "respond/responder_observer.h"
#include "sim/duration_mode.h"

#include <optional>

namespace yalta::sim {

struct SimOptions {
    DurationMode durations = DurationMode::Mid;
    // --explore: an action's duration becomes a choice (its minimum or its maximum) when
    // its end could come before or after something else scheduled; otherwise `durations`.
    bool chooseDurations = false;
    long long maxSteps = 100'000;
    std::optional<double> maxTime;
    // Watches the knowledge base's answers to the plan (tests compare them with a run's).
    respond::ResponderObserver *responderObserver = nullptr;
};

} // namespace yalta::sim
