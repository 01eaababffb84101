// The World's own state as JSON, for checkpoints: what the knowledge base does not hold.
#include "world/world.h"

#include <algorithm>

namespace yalta::world {

namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d &v) {
    return json::array({v.x(), v.y(), v.z()});
}

Eigen::Vector3d vec(const json &j) {
    if (!j.is_array() || j.size() != 3)
        throw json::other_error::create(501, "expected a vector of 3 numbers", &j);
    return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

const char *const kKinds[] = {"move", "track", "timed"};

} // namespace

json World::saveState() const {
    json state = {{"time", m_time}, {"effectors", json::object()}, {"tasks", json::array()}};
    for (const auto &[name, e] : m_effectors)
        state["effectors"][name] = {{"base", vec(e.base)},
                                    {"held", e.held},
                                    {"offset", vec(e.heldOffset)},
                                    {"blockedFrom", e.blockedFrom},
                                    {"blockedUntil", e.blockedUntil}};
    for (const auto &[id, task] : m_tasks)
        state["tasks"].push_back({{"action", task.action},
                                  {"kind", kKinds[static_cast<int>(task.kind)]},
                                  {"effectors", task.effectors},
                                  {"target", vec(task.target)},
                                  {"object", task.object},
                                  {"remaining", task.remaining},
                                  {"stopped", task.stopped}});
    state["faultsDone"] = m_faultDone;
    return state;
}

Status World::restoreState(const json &state) {
    // Read into copies first, so that a malformed state changes nothing.
    std::unordered_map<std::string, Effector> effectors;
    std::map<long, Task> tasks;
    std::vector<bool> faultsDone;
    double time = 0.0;
    try {
        time = state.at("time").get<double>();
        for (const auto &[name, e] : state.at("effectors").items())
            effectors[name] = Effector{vec(e.at("base")),
                                       "",
                                       e.at("held").get<std::string>(),
                                       vec(e.at("offset")),
                                       e.at("blockedFrom").get<double>(),
                                       e.at("blockedUntil").get<double>()};
        long id = 0;
        for (const json &t : state.at("tasks")) {
            Task task;
            task.action = t.at("action").get<std::string>();
            std::string kind = t.at("kind").get<std::string>();
            auto k = std::find(std::begin(kKinds), std::end(kKinds), kind);
            if (k == std::end(kKinds))
                return Status::failure("world state: unknown task kind '" + kind + "'");
            task.kind = static_cast<TaskKind>(k - std::begin(kKinds));
            task.effectors = t.at("effectors").get<std::vector<std::string>>();
            task.target = vec(t.at("target"));
            task.object = t.at("object").get<std::string>();
            task.remaining = t.at("remaining").get<double>();
            task.stopped = t.at("stopped").get<bool>();
            for (const std::string &name : task.effectors)
                effectors[name].task = task.action;
            tasks[id++] = std::move(task);
        }
        faultsDone = state.at("faultsDone").get<std::vector<bool>>();
    } catch (const json::exception &error) {
        // nlohmann reports a missing key or a wrong type by exception; it stops here.
        return Status::failure(std::string("world state: ") + error.what());
    }
    // Every name must be one this world and its KB know: a hand-edited state must not
    // leave the world holding or moving what is not there.
    for (const auto &[name, e] : effectors) {
        if (!m_effectors.count(name))
            return Status::failure("world state: /effectors/" + name + ": no effector '" + name
                                   + "' in this world");
        if (!e.held.empty() && !m_kb.findObject(e.held))
            return Status::failure("world state: /effectors/" + name + "/held: no object '" + e.held
                                   + "' in the knowledge base");
    }
    for (const auto &[id, task] : tasks)
        if (!task.object.empty() && !m_kb.findObject(task.object))
            return Status::failure("world state: /tasks/" + std::to_string(id)
                                   + "/object: no object '" + task.object
                                   + "' in the knowledge base");
    if (faultsDone.size() != m_faults.size())
        return Status::failure("world state: it was saved with " + std::to_string(faultsDone.size())
                               + " faults, this world has " + std::to_string(m_faults.size()));
    m_time = time;
    m_kb.setTime(time);
    m_effectors = std::move(effectors);
    m_tasks = std::move(tasks);
    m_nextTask = static_cast<long>(m_tasks.size());
    m_byAction.clear();
    for (const auto &[id, task] : m_tasks)
        m_byAction[task.action] = id;
    m_faultDone = std::move(faultsDone);
    return succeeded();
}

} // namespace yalta::world
