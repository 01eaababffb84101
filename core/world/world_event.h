#pragma once

#include <string>

namespace yalta::world {

enum class WorldEventKind {
    Ended,  // the primitive of `action` is done: Ract(action, end)
    Failed, // it cannot be done: the action is stopped and traps with `reason`
    Fault,  // an injected fault happened (to trace and to exercise alarms)
    // From a real robot only (control/robot.h): a progress line for the trace, an alarm of
    // the link itself for the operator (the connection lost), the link coming up.
    Feedback,
    Alarm,
    Link,
};

// What the simulated world, or a real robot, reports to the controller.
struct WorldEvent {
    WorldEventKind kind = WorldEventKind::Ended;
    std::string action; // "" for a fault on an idle effector
    std::string reason;
    double time = 0.0;

    bool operator==(const WorldEvent &) const = default;
};

} // namespace yalta::world
