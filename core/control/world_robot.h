#pragma once

#include "control/robot.h"
#include "world/world.h"

namespace yalta::control {

// The simulated world behind the robot seam: every call goes straight to the world, so a
// run against it is exactly what it was before the seam existed (the golden traces).
class WorldRobot : public Robot {
public:
    explicit WorldRobot(world::World &world)
        : m_world(world) {}

    std::vector<world::WorldEvent> start(const world::PrimitiveCall &call) override {
        return m_world.start(call);
    }
    void stop(const std::string &action) override { m_world.stop(action); }
    void back(const std::string &action) override { m_world.back(action); }
    void cancel(const std::string &action) override { m_world.cancel(action); }
    bool isRunning(const std::string &action) const override { return m_world.isRunning(action); }
    std::vector<world::WorldEvent> tick(double dt) override { return m_world.tick(dt); }

private:
    world::World &m_world;
};

} // namespace yalta::control
