#include "world/world.h"

#include <algorithm>

namespace yalta::world {

namespace {

Eigen::Vector3d toEigen(const expr::Vec3 &v) {
    return {v.x, v.y, v.z};
}

} // namespace

World::World(kb::KnowledgeBase &kb, std::vector<kb::FaultSpec> faults)
    : m_kb(kb)
    , m_faults(std::move(faults))
    , m_faultDone(m_faults.size(), false) {
    std::stable_sort(m_faults.begin(), m_faults.end(),
                     [](const kb::FaultSpec &a, const kb::FaultSpec &b) { return a.at < b.at; });
    m_time = kb.time();
    // Bases are taken now, before anything moves.
    kb.forEachObject([&](const kb::ObjectDef &object) {
        if (m_kb.read(object.name + ".effector") == std::optional<expr::Value>(true))
            effector(object.name);
    });
    m_kb.setSensorSource(this);
}

World::~World() {
    m_kb.setSensorSource(nullptr);
}

void World::stop(const std::string &action) {
    auto it = m_byAction.find(action);
    if (it != m_byAction.end())
        m_tasks[it->second].stopped = true;
}

void World::back(const std::string &action) {
    auto it = m_byAction.find(action);
    if (it != m_byAction.end())
        m_tasks[it->second].stopped = false;
}

void World::cancel(const std::string &action) {
    auto it = m_byAction.find(action);
    if (it != m_byAction.end())
        finish(it->second);
}

void World::finish(long id) {
    Task &task = m_tasks.at(id);
    for (const std::string &name : task.effectors)
        effector(name).task.clear();
    m_byAction.erase(task.action);
    m_tasks.erase(id);
}

std::vector<WorldEvent> World::tick(double dt) {
    std::vector<WorldEvent> events;
    double from = m_time;
    m_time += dt;
    m_kb.setTime(m_time);
    // A blockage counts from its exact time within the tick; a slip drops the object at
    // the end of the tick that reaches its time, after it moved with the effector so far.
    applyFaults(kb::FaultKind::Blocked, from, events);
    std::vector<long> done;
    for (auto &[id, task] : m_tasks) {
        if (task.stopped)
            continue;
        std::string failure;
        if (advance(task, from, dt, failure)) {
            events.push_back({WorldEventKind::Ended, task.action, "", m_time});
            done.push_back(id);
        } else if (!failure.empty()) {
            events.push_back({WorldEventKind::Failed, task.action, failure, m_time});
            done.push_back(id);
        }
    }
    applyFaults(kb::FaultKind::Slip, from, events);
    for (long id : done)
        finish(id);
    return events;
}

void World::applyFaults(kb::FaultKind kind, double from, std::vector<WorldEvent> &events) {
    for (std::size_t i = 0; i < m_faults.size(); ++i) {
        const kb::FaultSpec &fault = m_faults[i];
        if (m_faultDone[i] || fault.kind != kind || fault.at > m_time)
            continue;
        m_faultDone[i] = true;
        Effector &e = effector(fault.effector);
        std::string text;
        if (fault.kind == kb::FaultKind::Blocked) {
            e.blockedFrom = std::max(fault.at, from);
            e.blockedUntil = fault.at + fault.duration;
            text = fault.effector + " blocked for " + expr::numberText(fault.duration) + " s";
        } else if (e.held.empty()) {
            text = "slip on " + fault.effector + ", which holds nothing";
        } else {
            text = e.held + " slipped from " + fault.effector;
            e.held.clear();
        }
        events.push_back({WorldEventKind::Fault, e.task, text, m_time});
    }
}

bool World::advance(Task &task, double from, double dt, std::string &failure) {
    if (task.kind == TaskKind::Timed) {
        double free = dt;
        for (const std::string &name : task.effectors)
            free = std::min(free, freeTime(name, from, dt));
        task.remaining -= free;
        return task.remaining <= kArrival;
    }
    const std::string &name = task.effectors.front();
    if (task.kind == TaskKind::Track) {
        std::optional<Eigen::Vector3d> at = position(task.object);
        if (!at) {
            failure = "no position for '" + task.object + "'";
            return false;
        }
        if ((*at - effector(name).base).norm() > number(name + ".reach") + kArrival) {
            failure = task.object + " went out of reach of " + name;
            return false;
        }
        task.target = *at;
    }
    std::optional<Eigen::Vector3d> here = position(name);
    if (!here) {
        failure = "no position for '" + name + "'";
        return false;
    }
    double step = number(name + ".speed") * freeTime(name, from, dt);
    Eigen::Vector3d way = task.target - *here;
    double left = way.norm();
    if (left <= step + kArrival) {
        moveTo(name, task.target);
        return task.kind == TaskKind::Move;
    }
    if (step > 0)
        moveTo(name, *here + way * (step / left));
    return false;
}

// The part of [from, from + dt] the effector is not blocked.
double World::freeTime(const std::string &name, double from, double dt) const {
    auto it = m_effectors.find(name);
    if (it == m_effectors.end())
        return dt;
    double overlap =
        std::min(from + dt, it->second.blockedUntil) - std::max(from, it->second.blockedFrom);
    return dt - std::max(0.0, overlap);
}

void World::moveTo(const std::string &name, const Eigen::Vector3d &to) {
    m_kb.setValue(name + ".position", expr::Vec3{to.x(), to.y(), to.z()});
    const Effector &e = effector(name);
    if (!e.held.empty()) {
        Eigen::Vector3d carried = to + e.heldOffset;
        m_kb.setValue(e.held + ".position", expr::Vec3{carried.x(), carried.y(), carried.z()});
    }
}

std::string World::holding(const std::string &name) const {
    auto it = m_effectors.find(name);
    return it == m_effectors.end() ? std::string() : it->second.held;
}

std::optional<Eigen::Vector3d> World::base(const std::string &name) const {
    auto it = m_effectors.find(name);
    if (it == m_effectors.end())
        return std::nullopt;
    return it->second.base;
}

std::string World::effectorProblem(const std::string &name) const {
    if (!m_kb.findObject(name))
        return "unknown object '" + name + "'";
    if (m_kb.read(name + ".effector") != std::optional<expr::Value>(true))
        return "'" + name + "' is not an effector";
    if (!position(name))
        return "effector " + name + " has no position";
    for (const char *quantity : {"speed", "reach"}) {
        std::optional<expr::Value> v = m_kb.read(name + "." + quantity);
        if (!v || !std::holds_alternative<double>(*v))
            return "effector " + name + " has no " + quantity;
    }
    auto it = m_effectors.find(name);
    if (it != m_effectors.end() && !it->second.task.empty())
        return name + " is busy with action " + it->second.task;
    return "";
}

std::optional<Eigen::Vector3d> World::position(const std::string &object) const {
    std::optional<expr::Value> v = m_kb.read(object + ".position");
    if (!v || !std::holds_alternative<expr::Vec3>(*v))
        return std::nullopt;
    return toEigen(std::get<expr::Vec3>(*v));
}

double World::number(const std::string &path) const {
    std::optional<expr::Value> v = m_kb.read(path);
    return v && std::holds_alternative<double>(*v) ? std::get<double>(*v) : 0.0;
}

World::Effector &World::effector(const std::string &name) {
    auto it = m_effectors.find(name);
    if (it != m_effectors.end())
        return it->second;
    Effector &e = m_effectors[name];
    std::optional<expr::Value> base = m_kb.read(name + ".base");
    if (base && std::holds_alternative<expr::Vec3>(*base))
        e.base = toEigen(std::get<expr::Vec3>(*base));
    else if (std::optional<Eigen::Vector3d> at = position(name))
        e.base = *at;
    return e;
}

std::string
World::argText(const PrimitiveCall &call, const std::string &arg, std::string &problem) const {
    auto it = call.args.find(arg);
    if (it == call.args.end()) {
        problem = call.primitive + " needs (" + arg + ")";
        return "";
    }
    if (const std::string *s = std::get_if<std::string>(&it->second))
        return *s;
    problem = "argument " + arg + " of " + call.primitive + " must be an object name, found "
              + expr::valueText(it->second);
    return "";
}

std::optional<Eigen::Vector3d> World::target(const expr::Value &value, std::string &problem) const {
    if (const expr::Vec3 *v = std::get_if<expr::Vec3>(&value))
        return toEigen(*v);
    if (const std::string *name = std::get_if<std::string>(&value)) {
        if (std::optional<Eigen::Vector3d> at = position(*name))
            return at;
        problem = "no position for '" + *name + "'";
        return std::nullopt;
    }
    problem = "target of move must be a vector or an object name, found " + expr::valueText(value);
    return std::nullopt;
}

} // namespace yalta::world
