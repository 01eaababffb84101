#pragma once

#include "control/controller.h"
#include "control/trace_writer.h"
#include "exec/node_status.h"
#include "kb/world_file.h"
#include "monitor/kb_edits.h"
#include "monitor/operator_commands.h"
#include "monitor/resumed_ids.h"
#include "monitor/run_clock.h"
#include "monitor/status_feed.h"
#include "monitor/teleoperation.h"
#include "script/scripted_environment.h"
#include "util/result.h"

#include <QString>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace yalta::robot {
class AlarmPublisher;
class RobotLink;
class RobotSensors;
} // namespace yalta::robot

namespace yalta::monitor {

// One run of a plan in the studio (gui.md §3): it owns the knowledge base, the simulated
// world, the optional script and the execution controller, and the parts that act on the
// run: its clock (RunClock: the timer, step, speed), the operator's answers
// (OperatorCommands), teleoperation (Teleoperation) and the operator's edits of the KB
// (KbEdits). The controller's and the interpreter's observer callbacks become Qt signals;
// stateChanged() also repeats each part's.
class RunSession : public StatusFeed,
                   private control::ControllerObserver,
                   private exec::InterpreterObserver {
    Q_OBJECT

public:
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

    // The parts that act on the run.
    RunClock &clock() { return *m_clock; }
    const RunClock &clock() const { return *m_clock; }
    OperatorCommands &operatorCommands() { return *m_operatorCommands; }
    const OperatorCommands &operatorCommands() const { return *m_operatorCommands; }
    Teleoperation &teleoperation() { return *m_teleoperation; }
    KbEdits &kbEdits() { return *m_kbEdits; }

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
    // once per timer turn in which the run moved, and after each operator command or edit.
    void stateChanged();

private:
    RunSession(std::shared_ptr<lang::Program> program,
               kb::WorldFile file,
               std::unique_ptr<script::ScriptedEnvironment> script);
    Status resume(); // program() is a checkpoint: the controller continues its run
    // The run's controller from now on (made anew over a robot, or resumed), observed, and
    // the parts that act on it made for it; only while the session is being made, before
    // anyone holds its parts.
    void attach(std::unique_ptr<control::Controller> controller);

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
    // A run on a robot (createOnRobot): after the controller, so that they go before it.
    std::unique_ptr<robot::RobotSensors> m_sensors;
    std::unique_ptr<robot::RobotLink> m_link;
    // The alarms, published on the robot's side as `yalta run --robot` does.
    std::unique_ptr<robot::AlarmPublisher> m_alarmPublisher;
    Subscription m_alarmSubscription;
    // The parts act on all of the above: last, so that they go first.
    std::unique_ptr<RunClock> m_clock;
    std::unique_ptr<OperatorCommands> m_operatorCommands;
    std::unique_ptr<Teleoperation> m_teleoperation;
    std::unique_ptr<KbEdits> m_kbEdits;
};

} // namespace yalta::monitor
