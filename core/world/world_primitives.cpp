// The World's primitives (control.md §3): each checks what it needs, then either ends at
// once, fails at once with the reason, or becomes a task that tick() advances.
#include "world/world.h"

namespace yalta::world {

namespace {

std::string metres(double d) {
    return expr::numberText(d) + " m";
}

} // namespace

std::vector<WorldEvent> World::start(const PrimitiveCall &call) {
    std::string problem;
    if (m_byAction.count(call.action))
        problem = "action " + call.action + " is already running";
    else if (call.primitive == "move" || call.primitive == "track")
        problem = startMove(call, call.primitive == "track");
    else if (call.primitive == "grasp")
        problem = startGrasp(call);
    else if (call.primitive == "release")
        problem = startRelease(call);
    else if (call.primitive == "insert" || call.primitive == "align" || call.primitive == "turn")
        problem = startTimed(call, 2);
    else if (call.primitive == "wait")
        problem = startTimed(call, 0);
    else
        problem = "unknown primitive '" + call.primitive + "'";

    if (!problem.empty())
        return {WorldEvent{WorldEventKind::Failed, call.action, problem, m_time}};
    if (!m_byAction.count(call.action))
        return {WorldEvent{WorldEventKind::Ended, call.action, "", m_time}};
    return {};
}

std::string World::startMove(const PrimitiveCall &call, bool track) {
    std::string problem;
    std::string name = argText(call, "effector", problem);
    if (problem.empty())
        problem = effectorProblem(name);
    if (!problem.empty())
        return problem;
    Task task{call.action, track ? TaskKind::Track : TaskKind::Move, {name}, {}, {}, 0.0, false};
    if (track) {
        task.object = argText(call, "object", problem);
        if (problem.empty() && !position(task.object))
            problem = "no position for '" + task.object + "'";
    } else {
        auto it = call.args.find("target");
        if (it == call.args.end())
            return "move needs (target)";
        std::optional<Eigen::Vector3d> to = target(it->second, problem);
        if (to)
            task.target = *to;
    }
    if (!problem.empty())
        return problem;
    Eigen::Vector3d goal = track ? *position(task.object) : task.target;
    double fromBase = (goal - effector(name).base).norm();
    if (fromBase > number(name + ".reach") + kArrival)
        return "target out of reach of " + name + " (" + metres(fromBase) + " from its base, reach "
               + metres(number(name + ".reach")) + ")";
    addTask(std::move(task));
    return "";
}

std::string World::startGrasp(const PrimitiveCall &call) {
    std::string problem;
    std::string name = argText(call, "effector", problem);
    std::string object = problem.empty() ? argText(call, "object", problem) : "";
    if (problem.empty())
        problem = effectorProblem(name);
    if (!problem.empty())
        return problem;
    std::optional<Eigen::Vector3d> at = position(object);
    if (!at)
        return "no position for '" + object + "'";
    Effector &e = effector(name);
    if (!e.held.empty())
        return name + " already holds " + e.held;
    for (const auto &[other, state] : m_effectors)
        if (state.held == object)
            return object + " is held by " + other;
    double fromBase = (*at - e.base).norm();
    if (fromBase > number(name + ".reach") + kArrival)
        return object + " is out of reach of " + name + " (" + metres(fromBase) + " from its base)";
    double gap = (*at - *position(name)).norm();
    if (gap > kGraspDistance + kArrival)
        return object + " is not within 2 cm of " + name + " (" + metres(gap) + ")";
    e.held = object;
    e.heldOffset = *at - *position(name);
    return "";
}

std::string World::startRelease(const PrimitiveCall &call) {
    std::string problem;
    std::string name = argText(call, "effector", problem);
    if (problem.empty())
        problem = effectorProblem(name);
    if (!problem.empty())
        return problem;
    Effector &e = effector(name);
    if (e.held.empty())
        return name + " holds nothing";
    e.held.clear();
    return "";
}

std::string World::startTimed(const PrimitiveCall &call, int effectors) {
    Task task{call.action, TaskKind::Timed, {}, {}, {}, call.duration, false};
    std::string problem;
    for (int i = 1; i <= effectors && problem.empty(); ++i) {
        std::string name = argText(call, "effector" + std::to_string(i), problem);
        if (problem.empty())
            problem = effectorProblem(name);
        task.effectors.push_back(name);
    }
    if (!problem.empty())
        return problem;
    if (effectors == 2) {
        double gap = (*position(task.effectors[0]) - *position(task.effectors[1])).norm();
        if (gap > kGraspDistance + kArrival)
            return task.effectors[0] + " and " + task.effectors[1] + " are not within 2 cm ("
                   + metres(gap) + ")";
    }
    if (task.remaining > 0)
        addTask(std::move(task));
    return "";
}

Status World::jog(const std::string &name, const Eigen::Vector3d &delta) {
    std::string problem = effectorProblem(name);
    if (!problem.empty())
        return Status::failure(problem);
    Eigen::Vector3d to = *position(name) + delta;
    double fromBase = (to - effector(name).base).norm();
    if (fromBase > number(name + ".reach") + kArrival)
        return Status::failure("out of reach of " + name + " (" + metres(fromBase)
                               + " from its base)");
    moveTo(name, to);
    return succeeded();
}

void World::addTask(Task task) {
    long id = m_nextTask++;
    for (const std::string &name : task.effectors)
        effector(name).task = task.action;
    m_byAction[task.action] = id;
    m_tasks[id] = std::move(task);
}

} // namespace yalta::world
