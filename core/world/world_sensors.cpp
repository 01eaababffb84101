// The World's sensors (control.md §3): computed on read from the knowledge base's positions
// and the world's own state.
#include "world/world.h"

#include <limits>

namespace yalta::world {

bool World::provides(const std::string &object, const std::string &quantity) const {
    if (quantity == "min_clearance")
        return m_kb.findObject(object) != nullptr;
    if (quantity == "holding" || quantity == "moving" || quantity == "blocked")
        return m_effectors.count(object) > 0
               || m_kb.read(object + ".effector") == std::optional<expr::Value>(true);
    return false;
}

std::optional<expr::Value> World::sense(const std::string &object,
                                        const std::string &quantity) const {
    if (!provides(object, quantity))
        return std::nullopt;
    if (quantity == "min_clearance") {
        if (!position(object))
            return std::nullopt;
        return clearance(object);
    }
    auto it = m_effectors.find(object);
    if (quantity == "holding")
        return it == m_effectors.end() ? std::string() : it->second.held;
    bool blocked = it != m_effectors.end() && it->second.blockedFrom <= m_time
                   && m_time < it->second.blockedUntil;
    if (quantity == "blocked")
        return blocked;
    // moving: a motion of it runs, and nothing holds it back.
    if (it == m_effectors.end() || it->second.task.empty() || blocked)
        return false;
    const Task &task = m_tasks.at(m_byAction.at(it->second.task));
    return !task.stopped && task.kind != TaskKind::Timed;
}

// The distance to the nearest other body; an effector and what it holds touch by design,
// so they do not count for each other. +inf when there is no other body.
double World::clearance(const std::string &object) const {
    Eigen::Vector3d at = *position(object);
    std::string holder;
    for (const auto &[name, state] : m_effectors)
        if (state.held == object)
            holder = name;
    std::string held = holding(object);
    double nearest = std::numeric_limits<double>::infinity();
    m_kb.forEachObject([&](const kb::ObjectDef &other) {
        if (other.name == object || other.name == holder || other.name == held)
            return;
        if (std::optional<Eigen::Vector3d> p = position(other.name))
            nearest = std::min(nearest, (*p - at).norm());
    });
    return nearest;
}

} // namespace yalta::world
