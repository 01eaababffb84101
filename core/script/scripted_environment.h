#pragma once

#include "exec/signal.h"
#include "lang/declarations.h"
#include "script/environment_script.h"
#include "util/result.h"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace yalta::script {

// The environment of `yalta run --script` (cli.md §2): answers each output with the first
// `on` rule that matches it and is not used up, `after` its delay, and sends the `at`
// rules at their times. Keeps the simulated clock's schedule of inputs.
class ScriptedEnvironment {
public:
    explicit ScriptedEnvironment(EnvironmentScript script);

    // Schedules the answers to a reaction's outputs, emitted at time now.
    Status respond(const std::vector<exec::Signal> &outputs, double now);
    // The same for one output; true when a rule matched it (the script answers it: with
    // the embedded environment, the script's lines take precedence).
    Result<bool> respondTo(const exec::Signal &output, double now);
    bool hasDue(double now) const;
    std::optional<double> nextTime() const;
    // The inputs due at now, in the order they were scheduled.
    std::vector<exec::Signal> takeDue(double now);
    std::size_t undelivered() const { return m_queue.size(); }

    // A checkpoint's (script (hash H) (uses N ...) (order N) (input TIME SIGNAL) ...): each
    // rule's use count and the inputs scheduled, `at` lines not yet sent among them.
    lang::SExpr progress() const;
    // Whether a checkpoint's progress was written with this same script.
    bool sameScript(const lang::SExpr &progress) const;
    // Takes that progress back (only for the same script); a malformed one fails.
    Status restore(const lang::SExpr &progress);

private:
    void schedule(double time, exec::Signal signal);

    EnvironmentScript m_script;
    std::vector<int> m_uses;
    std::multimap<std::pair<double, long long>, exec::Signal> m_queue;
    long long m_order = 0;
    std::vector<std::string> m_arguments; // the last output's argument texts, their room reused
};

} // namespace yalta::script
