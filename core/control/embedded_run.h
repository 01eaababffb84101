#pragma once

#include "control/scripted_run.h"
#include "kb/world_file.h"

#include <memory>

namespace yalta::control {

// The embedded world compiled into the programs (resources/default.world.json): a
// workcell with the two arms bras1 and bras2, a male and a female connector, and the
// facts the report's §4.1 plan needs.
const char *defaultWorldText();

// Runs a checked program against the embedded environment (cli.md §1, control.md): the
// knowledge base and simulated world of `world`, the inference engine, and the script's
// lines first when there is one, on a simulated clock as fast as possible. The outcomes
// are runScripted's: the run stalls when nothing can happen without the operator.
// A checkpoint program continues its run: exactly when `world` is the world file saved
// beside it (with its "state") and the script is the same, else in recovery. Asked for,
// the result holds the run as a checkpoint and the KB and world as a world file.
RunResult runEmbedded(std::shared_ptr<lang::Program> program,
                      kb::WorldFile world,
                      script::ScriptedEnvironment *script,
                      const RunLimits &limits,
                      TraceWriter &trace,
                      bool wantCheckpoint = false);

} // namespace yalta::control
