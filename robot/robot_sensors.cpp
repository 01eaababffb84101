#include "robot/robot_sensors.h"

#include <cmath>
#include <limits>

namespace yalta::robot {

namespace {

std::optional<expr::Vec3> positionOf(const kb::KnowledgeBase &kb, const std::string &object) {
    std::optional<expr::Value> value = kb.read(object + ".position");
    if (!value)
        return std::nullopt;
    if (const expr::Vec3 *v = std::get_if<expr::Vec3>(&*value))
        return *v;
    return std::nullopt;
}

} // namespace

RobotSensors::RobotSensors(kb::KnowledgeBase &kb)
    : m_kb(kb) {
    m_kb.setSensorSource(this);
}

RobotSensors::~RobotSensors() {
    m_kb.setSensorSource(nullptr);
}

bool RobotSensors::provides(const std::string &object, const std::string &quantity) const {
    return quantity == "min_clearance" && m_kb.findObject(object) != nullptr;
}

bool RobotSensors::holdsEither(const std::string &a, const std::string &b) const {
    for (const auto &[key, fact] : m_kb.facts()) {
        if (fact.relation != "holds" || fact.args.size() != 2)
            continue;
        const std::string *x = std::get_if<std::string>(&fact.args[0]);
        const std::string *y = std::get_if<std::string>(&fact.args[1]);
        if (x && y && ((*x == a && *y == b) || (*x == b && *y == a)))
            return true;
    }
    return false;
}

std::optional<expr::Value> RobotSensors::sense(const std::string &object,
                                               const std::string &quantity) const {
    if (!provides(object, quantity))
        return std::nullopt;
    std::optional<expr::Vec3> at = positionOf(m_kb, object);
    if (!at)
        return std::nullopt;
    double nearest = std::numeric_limits<double>::infinity();
    m_kb.forEachObject([&](const kb::ObjectDef &other) {
        if (other.name == object || holdsEither(object, other.name))
            return;
        if (std::optional<expr::Vec3> p = positionOf(m_kb, other.name))
            nearest = std::min(nearest, std::hypot(p->x - at->x, p->y - at->y, p->z - at->z));
    });
    return nearest;
}

} // namespace yalta::robot
