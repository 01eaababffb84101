#pragma once

#include "control/controller.h"
#include "control/trace_writer.h"
#include "exec/node_status.h"
#include "kb/world_file.h"
#include "monitor/resumed_ids.h"
#include "monitor/status_feed.h"
#include "script/scripted_environment.h"
#include "util/result.h"

#include <QElapsedTimer>
#include <QString>
#include <QTimer>
#include <algorithm>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace yalta::robot {
class RobotLink;
class RobotSensors;
} // namespace yalta::robot

namespace yalta::monitor {

// One run of a plan in the studio (gui.md §3): it owns the knowledge base, the simulated
// world, the optional script and the execution controller, and drives the controller from
// a QTimer on the GUI thread. The simulated clock follows wall time scaled by speed()
// (0.1x-100x, or as fast as possible); each timer slot does bounded work (at most
// kMaxAdvancesPerSlot advances and about kSlotBudgetMs of wall time) so the window never
// freezes. The controller's and the interpreter's observer callbacks become Qt signals.
// Operator commands are queued to the controller and delivered at the next reaction.
class RunSession : public StatusFeed,
                   private control::ControllerObserver,
                   private exec::InterpreterObserver {
    Q_OBJECT

public:
    static constexpr int kSlotIntervalMs = 10;
    static constexpr int kSlotBudgetMs = 10;
    static constexpr int kMaxAdvancesPerSlot = 2000;
    static constexpr double kFastest = 0.0; // speed(): as fast as possible

    // A run of a checked program in a world (the embedded one when the file is empty) and
    // with a script (none when empty). The error says which file is wrong and why.
    // A checkpoint program continues its run (semantics.md §8): exactly with the world
    // file saved beside it (and the same script), else in recovery (resumed()).
    static Result<std::unique_ptr<RunSession>> create(std::shared_ptr<lang::Program> program,
                                                      const std::string &worldFile,
                                                      const std::string &scriptFile);
    // The same run on a ROS 2 robot through rosbridge (Run ▸ Environment): the KB of
    // `worldFile` fed from the robot's topics, the robot link of `bridgeFile` at `url`
    // (connecting in the background; robot_indicator.h shows it), robot time for the clock.
    static Result<std::unique_ptr<RunSession>> createOnRobot(std::shared_ptr<lang::Program> program,
                                                             const std::string &worldFile,
                                                             const std::string &url,
                                                             const std::string &bridgeFile);
    ~RunSession() override;
    // The robot link of a run on a robot, else none.
    robot::RobotLink *robotLink() const { return m_link.get(); }

    const lang::Program &program() const override { return *m_program; }
    // The run continues a checkpoint: exactly, or in recovery.
    std::optional<exec::ResumeMode> resumed() const { return m_resumed; }
    // Between reactions: writes the run as a checkpoint, `path` (C.yalta) and the KB and
    // world beside it (C.world.json), each atomically; the error says why not.
    Status saveCheckpoint(const std::string &path) const;
    // Writes the trace of the run so far to `path`, atomically: the JSON Lines of cli.md
    // §3 that `yalta run --trace` writes against a world, the operator's inputs and edits
    // included; a run that has completed gets its end line, one still going none. The
    // session keeps it for every run it drives; replay opens it.
    Status saveTrace(const std::string &path);
    // A node's status and loop count by the id it has in program(): a resumed run's nodes
    // are reported by their original ids (the session translates), a backup plan's with
    // its name as a prefix.
    exec::NodeStatus nodeStatus(const std::string &runId) const override;
    int nodeIterations(const std::string &runId) const override;
    // Online modification (semantics.md §9), between reactions: the controller verifies and
    // applies it; program() is the edited plan afterwards.
    exec::EditVerdict applyEdit(const exec::PlanEdit &edit);
    // The id in program() of an id the controller reports.
    std::string shownId(const std::string &runId) const { return m_ids.shown(runId); }
    const control::Controller &controller() const { return *m_controller; }
    kb::KnowledgeBase &kb() { return m_file.kb; }
    world::World &world() { return *m_world; }

    // The clock (control.md §4): paused until play(); step() performs one reaction.
    void play();
    void pause();
    void step();
    bool playing() const { return m_timer.isActive(); }
    void setSpeed(double speed); // simulated seconds per wall second; kFastest
    double speed() const { return m_speed; }
    // Runs headless until the plan completes or nothing can happen without the operator,
    // or maxAdvances; for --screenshot and tests. Returns whether the plan completed.
    bool runToEnd(long long maxAdvances = 1'000'000);
    // Runs headless up to the simulated time (every reaction and tick due by then; a run
    // that then waits for something scheduled later has its clock at `time`); for tests
    // and for stopping a run at a chosen moment.
    void runUntil(double time);
    // Completed, or stalled: nothing can happen without the operator.
    bool completed() const;
    bool stalled() const;
    // Something waits for the operator: an alternative, an event, a trapped or manual
    // action, a confirmation (a running action does not).
    bool waitsForOperator() const;
    // The trapped actions, by instance path.
    std::vector<std::string> trappedActions() const;
    // The run's state in words: "completed", "error: ...", "interrupted", "waiting for the
    // operator" (only when something does), "stalled", "paused", "running", the last three
    // followed by the trapped actions ("running, trapped: a.b").
    QString stateText() const;
    // The simulated clock as shown (issue 18): while the run waits for a scheduled input
    // it runs on at speed() from the last reaction's time towards the input's, as far as
    // the wall clock has taken it (at *fastest* it jumps); otherwise the controller's time.
    double clock() const { return std::max(m_clock, m_controller->time()); }

    // Operator inputs (control.md §4), delivered at the next reaction: at clock(), the
    // controller's clock following the one shown while the run waits (issue 18).
    void chooseBranch(const std::string &alternative, long long branch);
    void sendEvent(const std::string &event);
    void actOn(const std::string &action, const std::string &word); // redo back terminate stop end
    void confirm(const std::string &action);
    void interruptAll();
    void resumeAll();
    // Teleoperation: moves the effector by delta at once (world::World::jog); grasps an
    // object within 2 cm, or releases what the effector holds, through the world's
    // primitives. Each is logged as an operator edit; what the world refuses comes back.
    Status jog(const std::string &effector, double dx, double dy, double dz);
    Status grasp(const std::string &effector, const std::string &object);
    Status release(const std::string &effector);

    // The operator's edits of the knowledge base (the KB view, gui.md §3), at the current
    // simulated time: applied at once, logged as operator edits (the KB's own change lines
    // follow), and seen by the rules before the next reaction. A bad edit is refused with
    // the reason and changes nothing. Values and facts are typed as the language writes
    // them (kb/value_text.h); a value keeps its path's type.
    Status defineClass(const std::string &name, const std::string &parent);
    Status createInstance(const std::string &name,
                          const std::string &className,
                          const std::string &container);
    Status setValueText(const std::string &path, const std::string &text);
    Status addFactText(const std::string &text);
    Status removeFactText(const std::string &text);
    // Stock (docs/decisions.md): `count` new instances of className put into the container
    // `stock`, named CLASS_K with the first free K, at the stock's position when it has
    // one. Returns their names.
    Result<std::vector<std::string>>
    addStock(const std::string &stock, const std::string &className, int count);

    // What the robot reported of an action, for the operator panel: it was halted on the
    // robot (a stop, an interruption), where back resumes it; it runs in manual mode.
    bool halted(const std::string &action) const { return m_halted.count(action) > 0; }
    bool manual(const std::string &action) const { return m_manual.count(action) > 0; }
    // The stable id of a waiting action's node ("" when it waits for nothing).
    std::string nodeOfAction(const std::string &action) const;

signals:
    // After every reaction, once the statuses of its nodes have been announced.
    void reacted(long long step, double time);
    void signalTraced(long long step, double time, const QString &direction, const QString &text);
    void alarmRaised(double time,
                     const QString &action,
                     const QString &cause,
                     const QString &reason,
                     const QString &nodeId);
    void
    robotReported(double time, const QString &action, const QString &what, const QString &reason);
    void kbEdited(double time, const QString &text);
    void ruleTriggered(double time, const QString &action, const QString &rule);
    // Playing, paused, completed, stalled: the clock's state or the run's changed; also
    // once per timer turn in which the run moved.
    void stateChanged();
    // clock() moved on while the run waits for something scheduled (nothing else changed).
    void clockMoved(double time);

private:
    RunSession(std::shared_ptr<lang::Program> program,
               kb::WorldFile file,
               std::unique_ptr<script::ScriptedEnvironment> script);
    Status resume(); // program() is a checkpoint: the controller continues its run
    void slot();
    // One advance of the controller; false when nothing can happen.
    bool advanceOnce();
    // Advances while the next thing due is at `target` or before, at most `limit` times
    // and, with a budget, for about that many milliseconds; false when nothing can happen.
    bool advanceUntil(double target, int limit, int budgetMs);
    void queue(exec::Signal signal);

    // control::ControllerObserver
    void reaction(long long step,
                  double time,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction) override;
    void kbChanged(const kb::Change &change) override;
    void ruleFired(const kb::RuleFiring &firing) override;
    void robot(double time,
               const std::string &action,
               const std::string &what,
               const std::string &reason) override;
    void alarm(double time,
               const std::string &action,
               const std::string &cause,
               const std::string &reason) override;
    void operatorInput(double time, const exec::Signal &input) override;
    void operatorEdit(double time, const std::string &what) override;
    // After a successful operator edit: the controller logs it and the rules see it.
    Status edited(const std::string &what);
    Result<kb::Fact> declaredFact(const std::string &text) const;
    // exec::InterpreterObserver
    void statusChanged(const std::string &nodeId, exec::NodeStatus status) override;
    void loopIteration(const std::string &nodeId, int iteration) override;

    std::shared_ptr<lang::Program> m_program;
    kb::WorldFile m_file;
    std::unique_ptr<world::World> m_world;
    std::unique_ptr<script::ScriptedEnvironment> m_script;
    std::unique_ptr<control::Controller> m_controller;
    Subscription m_statusSubscription; // the controller's statuses, for the diagram
    std::ostringstream m_traceText;
    control::TraceWriter m_traceWriter{m_traceText};
    Subscription m_traceSubscription; // the controller's events, into m_traceWriter
    ResumedIds m_ids;
    std::optional<exec::ResumeMode> m_resumed;
    QTimer m_timer;
    QElapsedTimer m_wall; // since the last slot
    double m_speed = 1.0;
    double m_target = 0.0; // the simulated time the wall clock has reached
    double m_clock = 0.0;  // clock(): m_target, held short of the next thing due
    // pause() from inside a reaction (a breakpoint): the slot's loop stops after it.
    bool m_pauseRequested = false;
    std::set<std::string> m_halted;
    std::set<std::string> m_manual;
    // A run on a robot (createOnRobot): last, so that they go first.
    std::unique_ptr<robot::RobotSensors> m_sensors;
    std::unique_ptr<robot::RobotLink> m_link;
};

} // namespace yalta::monitor
