#pragma once

#include "exec/interpreter.h"
#include "kb/world_file.h"
#include "script/scripted_environment.h"
#include "world/world.h"

#include <string>

namespace yalta::control {

// The files of a checkpoint against the world (cli.md --checkpoint): C.yalta holds the
// plan and the controller's state, C.world.json beside it the KB and the world's.

// C.yalta -> C.world.json; a name without .yalta gets .world.json appended.
std::string checkpointWorldFile(const std::string &checkpointFile);

// The KB as a world file with its faults and the world's own state ("state").
std::string checkpointWorldText(const kb::KnowledgeBase &kb,
                                const std::vector<kb::FaultSpec> &faults,
                                const world::World &world);

// How a checkpoint continues against `file`: exactly when it was written against a world,
// the world file holds the world's saved state and the script (if any) is the one whose
// progress it holds — the world's and the script's states are then restored —, otherwise
// in recovery (semantics.md §8). A malformed saved state is an error, the world unchanged.
Result<exec::ResumeMode> prepareResume(const lang::Program &checkpoint,
                                       const kb::WorldFile &file,
                                       world::World &world,
                                       script::ScriptedEnvironment *script);

} // namespace yalta::control
