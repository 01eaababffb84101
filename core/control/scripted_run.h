#pragma once

#include "control/trace_writer.h"
#include "lang/program.h"
#include "script/scripted_environment.h"

#include <memory>
#include <optional>
#include <string>

namespace yalta::control {

struct RunLimits {
    long long maxSteps = 1'000'000;
    std::optional<double> maxTime;
    // Ends the run as `limit` once this step's reaction is done (cli.md --stop-at-step).
    std::optional<long long> stopAtStep;
};

enum class Outcome { Completed, Stalled, Deadlock, Limit, ScriptError, BadCheckpoint };

const char *outcomeName(Outcome outcome);

struct RunResult {
    Outcome outcome = Outcome::Completed;
    long long step = 0;
    double time = 0.0;
    std::string error; // ScriptError, BadCheckpoint: "LINE:COL: message" in the file
    // A checkpoint program was resumed without its script's progress (semantics.md §8).
    bool recovered = false;
    // Asked for: the run as a checkpoint when it ended (not after an error).
    std::optional<lang::Program> checkpoint;
    // With the embedded environment: the KB and the world's state as a world file (cli.md
    // C.world.json); or why no checkpoint could be written (a backup plan was running).
    std::optional<std::string> worldCheckpoint;
    std::string checkpointError;
};

// Runs a checked program against a scripted environment on a simulated clock (cli.md
// §1-§3): the first reaction at time 0 with no input; then, while the plan can move
// without input, reactions at the same time; otherwise the clock jumps to the next
// scheduled input. Every reaction and the end go to the trace.
// A checkpoint program continues its run: exactly, from its step and time, when it holds
// this script's progress; otherwise in recovery, its waiting nodes asking again.
RunResult runScripted(std::shared_ptr<lang::Program> program,
                      script::ScriptedEnvironment &environment,
                      const RunLimits &limits,
                      TraceWriter &trace,
                      bool wantCheckpoint = false);

} // namespace yalta::control
