#pragma once

#include "kb/fault_spec.h"
#include "kb/knowledge_base.h"
#include "kb/sensor_source.h"
#include "util/result.h"
#include "world/primitive_call.h"
#include "world/world_event.h"

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::world {

// The simulated robot of control.md §3. The knowledge base is the one store of the
// world's state: every body is a KB object with a `position` attribute, an effector one
// with `effector: true`, a `speed` (m/s) and a `reach` (m, measured from its `base`, by
// default its position when the world first saw it). The world keeps only what a KB
// does not hold: the running primitives, the grasps, the faults. Each tick it moves the
// effectors, writes the new positions into the KB (so they are traced, and the rules see
// them), and returns the primitives that ended or failed. It installs itself as the KB's
// sensor source (min_clearance, holding, moving, blocked). The KB must outlive it.
class World : public kb::SensorSource {
public:
    static constexpr double kDefaultTick = 0.05;   // s (control.md §2)
    static constexpr double kGraspDistance = 0.02; // m: "within 2 cm"

    explicit World(kb::KnowledgeBase &kb, std::vector<kb::FaultSpec> faults = {});
    ~World() override;
    World(const World &) = delete;
    World &operator=(const World &) = delete;

    // Starts a primitive. An instantaneous one (grasp, release, a zero duration) ends at
    // once; one that cannot be done fails at once; both come back here.
    std::vector<WorldEvent> start(const PrimitiveCall &call);
    // Qact(a, stop) halts the action where it is; back resumes it from there; cancel
    // forgets it (terminate, or the end of a continuous action).
    void stop(const std::string &action);
    void back(const std::string &action);
    void cancel(const std::string &action);
    bool isRunning(const std::string &action) const { return m_byAction.count(action) > 0; }

    // Advances the simulated time by dt: faults due, motions, primitives that end or fail.
    std::vector<WorldEvent> tick(double dt = kDefaultTick);
    double time() const { return m_time; }

    // Teleoperation (manual mode, control.md §4): moves an idle effector by delta at once,
    // with what it holds; refused out of reach or while a primitive uses it.
    Status jog(const std::string &effector, const Eigen::Vector3d &delta);

    // The object an effector holds, "" if none.
    std::string holding(const std::string &effector) const;
    // Where an effector's reach is measured from; none for a body that is no effector.
    std::optional<Eigen::Vector3d> base(const std::string &effector) const;

    // What the world holds beside the knowledge base (time, bases, grasps, blockages,
    // running primitives, faults done), for a checkpoint (control.md §6): a world made
    // over the saved KB with the same faults, then restored, runs on exactly the same.
    nlohmann::json saveState() const;
    // Refused whole (the world is unchanged) when the state is malformed.
    Status restoreState(const nlohmann::json &state);

    bool provides(const std::string &object, const std::string &quantity) const override;
    std::optional<expr::Value> sense(const std::string &object,
                                     const std::string &quantity) const override;

private:
    // Motions end, and distances are compared, to this much (m): below any sensor's
    // resolution, above the rounding of summed ticks.
    static constexpr double kArrival = 1e-9;

    enum class TaskKind { Move, Track, Timed };

    struct Task {
        std::string action;
        TaskKind kind = TaskKind::Timed;
        std::vector<std::string> effectors;               // Move/Track: one; insert/align/turn: two
        Eigen::Vector3d target = Eigen::Vector3d::Zero(); // Move
        std::string object;                               // Track: the followed object
        double remaining = 0.0;                           // Timed
        bool stopped = false;
    };

    struct Effector {
        Eigen::Vector3d base = Eigen::Vector3d::Zero();
        std::string task; // the action using it, "" when idle
        std::string held;
        Eigen::Vector3d heldOffset = Eigen::Vector3d::Zero();
        double blockedFrom = 0.0;
        double blockedUntil = -1.0;
    };

    // start() by primitive; each returns the reason it cannot be done, "" when started.
    std::string startMove(const PrimitiveCall &call, bool track);
    std::string startGrasp(const PrimitiveCall &call);
    std::string startRelease(const PrimitiveCall &call);
    std::string startTimed(const PrimitiveCall &call, int effectors);
    void addTask(Task task);

    void applyFaults(kb::FaultKind kind, double from, std::vector<WorldEvent> &events);
    // Advances one task by dt; true when it ended, or false with a reason when it failed.
    bool advance(Task &task, double from, double dt, std::string &failure);
    double freeTime(const std::string &effector, double from, double dt) const;
    void moveTo(const std::string &effector, const Eigen::Vector3d &to);
    void finish(long id);

    // Reads from the knowledge base, with the reason when the value is missing or mistyped.
    std::string effectorProblem(const std::string &name) const;
    std::optional<Eigen::Vector3d> position(const std::string &object) const;
    double number(const std::string &path) const;
    Effector &effector(const std::string &name);
    std::string
    argText(const PrimitiveCall &call, const std::string &arg, std::string &problem) const;
    std::optional<Eigen::Vector3d> target(const expr::Value &value, std::string &problem) const;
    double clearance(const std::string &object) const;

    kb::KnowledgeBase &m_kb;
    std::vector<kb::FaultSpec> m_faults; // sorted by time
    std::vector<bool> m_faultDone;
    double m_time = 0.0;
    std::unordered_map<std::string, Effector> m_effectors;
    std::map<long, Task> m_tasks; // by start order, so that events come in that order
    std::map<std::string, long> m_byAction;
    long m_nextTask = 0;
};

} // namespace yalta::world
