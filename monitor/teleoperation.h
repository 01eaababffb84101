#pragma once

#include "util/result.h"

#include <QObject>
#include <string>

namespace yalta::control {
class Controller;
}
namespace yalta::kb {
class KnowledgeBase;
}
namespace yalta::world {
class World;
struct PrimitiveCall;
} // namespace yalta::world

namespace yalta::monitor {

// The teleoperation pad's commands (gui.md §3: for `manual` actions and after an
// accident): moves an effector by a delta at once (world::World::jog), grasps an object
// within 2 cm or releases what the effector holds, through the simulated world's
// primitives, at the controller's time. Each is logged as an operator edit, which the
// rules see before the next reaction; what the world refuses comes back. A run on a real
// robot refuses them all: the robot has its own controls. RunSession owns it; the
// controller, the KB and the world must outlive it. It emits stateChanged() after every
// edit: a rule may have asked for something.
class Teleoperation : public QObject {
    Q_OBJECT

public:
    Teleoperation(control::Controller &controller,
                  kb::KnowledgeBase &kb,
                  world::World &world,
                  bool onRobot,
                  QObject *parent = nullptr);

    Status jog(const std::string &effector, double dx, double dy, double dz);
    Status grasp(const std::string &effector, const std::string &object);
    Status release(const std::string &effector);

signals:
    void stateChanged();

private:
    Status refusedOnRobot() const;
    // Runs an instantaneous primitive of the operator's: it ends (or fails) within start().
    Status perform(const world::PrimitiveCall &call, const std::string &what);
    Status logged(const std::string &what);

    control::Controller &m_controller;
    kb::KnowledgeBase &m_kb;
    world::World &m_world;
    bool m_onRobot;
};

} // namespace yalta::monitor
