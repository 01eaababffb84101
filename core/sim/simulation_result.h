#pragma once

#include "kb/fact.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace yalta::sim {

// One run of an action instance: from its start (a composite: its preconditions passed)
// to its end (its effects applied). `end` is the run's last time when it never ended.
struct ActionInterval {
    std::string name; // instance path, `chercher_male.aller_objet`
    double start = 0.0;
    double end = 0.0;
    bool ended = true; // false: still running (or trapped) when the run stopped
};

// When one fact of the knowledge base held: half-open spans [from, to), in time order.
// A fact still true at the end of the run has its last span closed at that time.
struct FactTimeline {
    kb::Fact fact;
    std::vector<std::pair<double, double>> spans;
};

// A precondition that did not hold: the action, the time it was checked, the expression
// as the class writes it, and why (does not hold, cannot be evaluated).
struct PreFailure {
    std::string action;
    double time = 0.0;
    std::string pre;
    std::string why;
};

enum class SimOutcome {
    Completed, // the plan's term reduced entirely
    Trapped,   // a precondition failed and nothing (no script line) redid or ended it
    Stalled,   // it waits for an event or an answer that nothing will send
    Limit,     // --max-steps or --max-time reached
};

const char *simOutcomeName(SimOutcome outcome);

// Everything one simulated execution recorded (cli.md `yalta simulate`, report §2.1.3).
struct SimulationResult {
    SimOutcome outcome = SimOutcome::Completed;
    double endTime = 0.0;
    long long steps = 0;
    std::string detail;                  // what stopped a run that did not complete, for people
    std::vector<ActionInterval> actions; // in start order
    std::vector<FactTimeline> facts;     // in order of first truth
    std::vector<PreFailure> failures;    // in time order
    // The branch taken at each alternative, by its name (`1`, `cm.7`), from 1.
    std::map<std::string, long long> branches;

    bool completed() const { return outcome == SimOutcome::Completed; }
};

} // namespace yalta::sim
