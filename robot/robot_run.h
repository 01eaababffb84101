#pragma once

#include "control/scripted_run.h"
#include "kb/world_file.h"
#include "robot/bridge_file.h"

#include <memory>
#include <string>

namespace yalta::robot {

struct RobotRunResult {
    control::RunResult run;
    // Why the run did not start: the robot could not be reached (cli.md: exit 1).
    std::string linkError;
};

// Runs a checked program on a real robot through rosbridge (yalta run --robot URL
// --bridge B): the knowledge base of `world` with the robot's sensors over it (clearances
// from the positions the robot's topics write), the robot link at `url`, the
// script's lines first when there is one; the clock is robot time. Drives the controller
// from a Qt event loop (a QCoreApplication is made when there is none): no blocking wait.
// The header is Qt-free so that the CLI can call it whatever it is built with.
RobotRunResult runOnRobot(std::shared_ptr<lang::Program> program,
                          kb::WorldFile world,
                          const BridgeFile &bridge,
                          const std::string &url,
                          script::ScriptedEnvironment *script,
                          const control::RunLimits &limits,
                          control::TraceWriter &trace);

} // namespace yalta::robot
