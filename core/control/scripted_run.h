#pragma once

#include "control/scripted_environment.h"
#include "control/trace_writer.h"
#include "lang/program.h"

#include <memory>
#include <optional>
#include <string>

namespace yalta::control {

struct RunLimits {
    long long maxSteps = 1'000'000;
    std::optional<double> maxTime;
};

enum class Outcome { Completed, Stalled, Deadlock, Limit, ScriptError };

const char *outcomeName(Outcome outcome);

struct RunResult {
    Outcome outcome = Outcome::Completed;
    long long step = 0;
    double time = 0.0;
    std::string error; // ScriptError: "LINE:COL: message" of the script
};

// Runs a checked program against a scripted environment on a simulated clock (cli.md
// §1-§3): the first reaction at time 0 with no input; then, while the plan can move
// without input, reactions at the same time; otherwise the clock jumps to the next
// scheduled input. Every reaction and the end go to the trace.
RunResult runScripted(std::shared_ptr<lang::Program> program,
                      ScriptedEnvironment &environment,
                      const RunLimits &limits,
                      TraceWriter &trace);

} // namespace yalta::control
