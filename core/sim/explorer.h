#pragma once

#include "sim/simulator.h"

#include <atomic>
#include <string>
#include <vector>

namespace yalta::sim {

// One explored execution that did not complete: the choices that decided it, and why.
struct ExploredFailure {
    std::vector<Decision> choices;
    SimOutcome outcome = SimOutcome::Trapped;
    std::string why;
};

struct ExploreResult {
    bool found = false;
    // The witness when found; otherwise the first execution (every first choice).
    Execution shown;
    long long executions = 0;
    bool budgetExhausted = false; // stopped by the budget before the search was over
    // Stopped by an execution that reached the step or time limit: one that does not end
    // under these choices would not end either with only its last choices changed, and
    // each costs the whole limit, so the search does not go on (raise the limit).
    bool limitReached = false;
    bool cancelled = false; // stopped by the caller's cancel flag between two executions
    std::vector<ExploredFailure> failures; // in the order explored
};

// `--explore` (cli.md, issue 7): a depth-first search over the choices a simulation
// makes (the alternatives' branches, and the duration bounds that can reorder events) for
// one execution in which every precondition holds and the plan completes. Each execution
// replays a prefix of choices; when one fails, only the choices made before its fate was
// sealed are varied, deepest first: executions sharing a failing prefix are never run.
class Explorer {
public:
    // cancel, when given, is read before each execution (the studio's worker thread sets
    // it from the GUI thread): the search then stops with what it has.
    Explorer(const Simulator &simulator,
             long long budget,
             const std::atomic<bool> *cancel = nullptr)
        : m_simulator(simulator)
        , m_budget(budget)
        , m_cancel(cancel) {}

    // An error is the script's or the world's, as for Simulator::run.
    Result<ExploreResult> explore() const;

private:
    const Simulator &m_simulator;
    long long m_budget;
    const std::atomic<bool> *m_cancel;
};

} // namespace yalta::sim
