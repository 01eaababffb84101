#include "monitor/teleoperation.h"

#include "control/controller.h"
#include "world/primitive_call.h"

namespace yalta::monitor {

Teleoperation::Teleoperation(control::Controller &controller,
                             kb::KnowledgeBase &kb,
                             world::World &world,
                             bool onRobot,
                             QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_kb(kb)
    , m_world(world)
    , m_onRobot(onRobot) {}

Status Teleoperation::refusedOnRobot() const {
    return Status::failure("on a robot, teleoperate with the robot's own controls");
}

Status Teleoperation::jog(const std::string &effector, double dx, double dy, double dz) {
    if (m_onRobot)
        return refusedOnRobot();
    m_kb.setTime(m_controller.time());
    Status moved = m_world.jog(effector, Eigen::Vector3d(dx, dy, dz));
    if (!moved)
        return moved;
    return logged("jog " + effector + " by " + expr::valueText(expr::Vec3{dx, dy, dz}));
}

Status Teleoperation::grasp(const std::string &effector, const std::string &object) {
    world::PrimitiveCall call{"operator." + effector, "grasp", {}, 0.0};
    call.args["effector"] = effector;
    call.args["object"] = object;
    return perform(call, "grasp " + object + " with " + effector);
}

Status Teleoperation::release(const std::string &effector) {
    world::PrimitiveCall call{"operator." + effector, "release", {}, 0.0};
    call.args["effector"] = effector;
    return perform(call, "release with " + effector);
}

Status Teleoperation::perform(const world::PrimitiveCall &call, const std::string &what) {
    if (m_onRobot)
        return refusedOnRobot();
    m_kb.setTime(m_controller.time());
    for (const world::WorldEvent &e : m_world.start(call))
        if (e.kind == world::WorldEventKind::Failed)
            return Status::failure(e.reason);
    return logged(what);
}

// The controller logs it and the rules see it.
Status Teleoperation::logged(const std::string &what) {
    m_controller.operatorEdited(what);
    emit stateChanged(); // a rule may have asked for something: the run can move again
    return succeeded();
}

} // namespace yalta::monitor
