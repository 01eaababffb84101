#pragma once

#include "world/primitive_call.h"
#include "world/world_event.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::control {

// The robot seam of control.md §3: what the controller asks of whatever runs the
// primitives, the simulated world (WorldRobot) or a real robot behind a link that lives
// outside the core (robot/, rosbridge). Qt-free, so the core stays Qt-free.
class Robot {
public:
    virtual ~Robot() = default;

    // Starts a primitive; what ends or fails at once comes back here.
    virtual std::vector<world::WorldEvent> start(const world::PrimitiveCall &call) = 0;
    // Qact(a, stop) halts the action, back resumes it, cancel forgets it.
    virtual void stop(const std::string &action) = 0;
    virtual void back(const std::string &action) = 0;
    virtual void cancel(const std::string &action) = 0;
    virtual bool isRunning(const std::string &action) const = 0;
    // The controller's clock moved on by dt: what ended, failed or happened meanwhile.
    virtual std::vector<world::WorldEvent> tick(double dt) = 0;

    // A real robot keeps its own time (network wall-clock, seconds since the run began):
    // the controller's clock follows it instead of jumping to the next scheduled moment.
    // None for a simulated robot.
    virtual std::optional<double> clock() const { return std::nullopt; }
    // Something arrived from a real robot that poll() will return or apply.
    virtual bool pending() const { return false; }
    // What arrived from a real robot since the last call (results, feedback, link
    // alarms), handled at the robot's time; the KB's attributes fed from the robot are
    // written then too, at the KB's time. A simulated robot has nothing pending.
    virtual std::vector<world::WorldEvent> poll() { return {}; }
};

} // namespace yalta::control
