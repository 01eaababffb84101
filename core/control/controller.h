#pragma once

#include "control/controller_observer.h"
#include "control/controller_observers.h"
#include "control/robot.h"
#include "exec/interpreter.h"
#include "exec/interpreter_observers.h"
#include "kb/inference_engine.h"
#include "kb/knowledge_base.h"
#include "lang/action_classes.h"
#include "respond/plan_responder.h"
#include "script/scripted_environment.h"
#include "world/world.h"

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace yalta::control {

// The execution controller of control.md §4-§6 around one interpreter: it answers the
// plan's outputs from the knowledge base and the inference engine (Qval, Qcond, Qact pre
// and effet), drives the robot (start, stop, back, the end of continuous actions), turns
// the robot's events and the rules' requests into the plan's inputs, raises the timing
// alarms, and queues the operator's inputs (Ralt, Revent, Ract, Rconfirm) for the next
// reaction. A script, when there is one, answers first: an output one of its `on` rules
// matches is the script's to answer. Single-threaded and never blocking: the GUI calls
// advance() from its timer, the CLI in a loop.
class Controller : public kb::KbObserver {
public:
    struct Options {
        double tick = world::World::kDefaultTick;
    };

    Controller(std::shared_ptr<lang::Program> program,
               kb::KnowledgeBase &kb,
               world::World &world,
               script::ScriptedEnvironment *script,
               ControllerObserver &observer,
               Options options);
    // The same over any robot behind the seam (control/robot.h), a real one included; the
    // robot must outlive the controller.
    Controller(std::shared_ptr<lang::Program> program,
               kb::KnowledgeBase &kb,
               Robot &robot,
               script::ScriptedEnvironment *script,
               ControllerObserver &observer,
               Options options);
    ~Controller() override;
    Controller(const Controller &) = delete;
    Controller &operator=(const Controller &) = delete;

    enum class Advance {
        Reacted, // one reaction of the plan
        Waited,  // the clock moved on to the next thing that can happen
        Idle,    // nothing can happen any more without the operator (or the plan completed)
    };
    // One reaction when there are inputs (or the plan can move without any); otherwise
    // the clock moves: a tick while the robot moves, else straight to the next scheduled
    // input, fault or timing alarm. A script error ends the run: error() says it.
    Advance advance();
    // The time of the reaction or tick advance() would perform next (for --max-time).
    std::optional<double> nextTime() const;
    // The monitor's clock (issue 18): while the run waits for something scheduled later (a
    // script's input, a fault, a deadline) and the robot is still, the clock moves on to t
    // as the operator sees it run, the world and the rules ticking as in advance()'s wait,
    // so that an operator's input queued then reacts at the time shown. Nothing moves when
    // t is not after time(), when t is past nextTime(), when something is due now, while
    // interrupted or while the robot moves (its ticks keep the clock within one tick of
    // the display, on their own grid). advance() alone, the CLI's way, never calls it.
    // Returns time().
    double advanceClockTo(double t);

    // Operator inputs, delivered at the next reaction in order (control.md §4).
    void queueOperatorInput(exec::Signal input);
    // Interrupt all: every running atomic action is stopped and the clock pauses; resume
    // sends back to each action the interrupt trapped and restarts the clock.
    void interruptAll();
    void resumeAll();
    // The operator edited the knowledge base or the world between two reactions: logged,
    // and the rules see the edit now rather than at the next tick (a plan waiting for the
    // operator has no next tick); what they request is handled as usual.
    void operatorEdited(const std::string &what);
    bool interrupted() const { return m_interrupted; }

    // Online modification of the main plan (semantics.md §9): would the edit be accepted,
    // and the edit itself, logged as the operator's when accepted (controller_edit.cpp).
    exec::EditVerdict verifyEdit(const exec::PlanEdit &edit) const;
    exec::EditVerdict applyEdit(const exec::PlanEdit &edit);
    // The main plan's interpreter.
    const exec::Interpreter &interpreter() const { return *m_runs.front()->interpreter; }
    // One more observer of everything the controller does (the one given to the
    // constructor hears it all the run long), until the returned handle goes.
    [[nodiscard]] Subscription observe(ControllerObserver &observer);
    // The interpreters' per-node status and loop reports (the monitor's diagram listens),
    // until the returned handle goes; a backup plan's node ids are prefixed with its name
    // and a slash ("repli/0.0").
    [[nodiscard]] Subscription observeInterpreters(exec::InterpreterObserver &observer);
    // The main plan and every backup plan have completed.
    bool completed() const;
    // What the main plan and the backup plans wait for, backup nodes prefixed as above.
    std::vector<exec::Waiting> waiting() const;
    // A node's status and loop count by its run-time id, a backup's prefixed as above.
    exec::NodeStatus status(const std::string &runId) const;
    int iterations(const std::string &runId) const;
    // The backup plans launched so far (control.md §2), in launch order; a name may come
    // back when a backup plan is launched again after its end.
    std::vector<std::string> backups() const;
    long long step() const { return m_step; }
    double time() const { return m_time; }
    // The KB's answers to the plans' queries (a ResponderObserver can watch them).
    respond::PlanResponder &responder() { return m_responder; }
    // The time of the last reaction (the end line's, cli.md §3): the clock may have moved
    // on since, to a tick or a deadline that led to no reaction.
    double lastReactionTime() const { return m_lastReaction; }
    const std::optional<std::string> &error() const { return m_error; }
    // The actions whose start waits for the operator's confirmation (mode semi).
    const std::set<std::string> &awaitingConfirmation() const { return m_awaitingConfirm; }

    // Between reactions: the run as a checkpoint program (semantics.md §8): the main
    // plan's residual term and context, `extra` (the script's progress), and
    // `(controller ...)`, the controller's own state. The KB and the world are saved beside
    // it (kb::worldJson, World::saveState). Refused while a backup plan runs.
    Result<lang::Program> checkpoint(std::vector<lang::SExpr> extra = {}) const;
    // Continues a checkpoint's run. Exact: the controller's state comes back from
    // `(controller ...)`, and the KB and world must be those saved beside it; the run
    // then goes on as if never stopped. Recovery: from the checkpoint's time, every waiting
    // node asks its question again (semantics.md §8). A malformed state is a positioned
    // error.
    static Result<std::unique_ptr<Controller>> resume(std::shared_ptr<lang::Program> checkpoint,
                                                      kb::KnowledgeBase &kb,
                                                      world::World &world,
                                                      script::ScriptedEnvironment *script,
                                                      ControllerObserver &observer,
                                                      Options options,
                                                      exec::ResumeMode mode);

    void changed(const kb::Change &change) override;

private:
    // Both public constructors: `owned` is the simulated world's adapter, or none.
    Controller(std::shared_ptr<lang::Program> program,
               kb::KnowledgeBase &kb,
               std::unique_ptr<Robot> owned,
               Robot *robot,
               script::ScriptedEnvironment *script,
               ControllerObserver &observer,
               Options options);

    // One plan the controller runs: the main one, or a backup plan launched by a rule.
    struct PlanRun {
        std::string backup; // "" for the main plan, else the composite instance it runs
        std::shared_ptr<lang::Program> program;
        std::unique_ptr<exec::Interpreter> interpreter;
        std::unique_ptr<exec::InterpreterObserver> prefixer; // backups: ids get "name/"
        Subscription observed;            // the interpreter's reports, into m_interpreterObservers
        std::vector<exec::Signal> inputs; // for its next reaction, in arrival order
        exec::Reaction room; // the last reaction's vectors, whose room the next one reuses
        bool started = false;
    };

    struct Running {
        const lang::ClassDecl *cls = nullptr;
        expr::Params params;
        // While it runs, now - startedAt is how long it has run: a span spent trapped
        // after a stop does not count (back moves startedAt on by that span).
        double startedAt = 0.0;
        bool lateRaised = false;
        bool onRobot = false; // auto: the world runs its primitive
        bool halted = false;  // stopped on the robot, where back resumes it
        PlanRun *run = nullptr;
        // Trapped after a stop: the time it had run then, its clock paused until back.
        std::optional<double> ranBeforeTrap;

        double runTime(double now) const { return ranBeforeTrap.value_or(now - startedAt); }
    };

    // The wait's move of the clock: the world, the rules and the deadlines at `time`.
    void moveClockTo(double time);
    void react(PlanRun &run, std::vector<exec::Signal> inputs);
    void route(const exec::Signal &output, PlanRun &run);
    void answerAction(const exec::Signal &output, PlanRun &run);
    void start(const std::string &action,
               const lang::ClassDecl &cls,
               const expr::Params &params,
               PlanRun &run);
    void startOnRobot(const std::string &action);
    void stopped(const std::string &action);
    void halt(const std::string &action, const std::string &why);
    // A motion the world still holds for the action (halted by a stop) is cancelled.
    void dropHaltedMotion(const std::string &action, const std::string &why);
    void handle(const std::vector<world::WorldEvent> &events);
    void handle(const std::vector<kb::ControlRequest> &requests);
    void reportFirings();
    void checkTiming();
    // An answer for the run that owns the action it names (the main plan by default).
    void input(exec::Signal signal) { ownerOf(signal.subject).inputs.push_back(std::move(signal)); }
    PlanRun &ownerOf(const std::string &action);
    // The index in m_runs of the run a script's or the operator's input is for: the one
    // that owns or waits for what it names (controller_backups.cpp).
    std::size_t runFor(const exec::Signal &signal) const;
    void launchBackup(const std::string &action, const std::string &by);
    Status restoreState(const lang::SExpr &state); // controller_checkpoint.cpp
    // Gives the run's interpreter reports to m_interpreterObservers, prefixed for a backup.
    void connectObservers(PlanRun &run);
    // The run a run-time id belongs to, and the id within it.
    std::pair<const PlanRun *, std::string> runOfId(const std::string &runId) const;
    lang::Mode modeOf(const lang::ClassDecl &cls, const expr::Params &params) const;
    bool robotBusy() const;
    // With a robot that keeps its own time (control/robot.h): handles what arrived, at the
    // robot's time, or holds the clock while the next moment is still ahead on it; true
    // then, with `advanced` saying so. False: advance() goes on as with a simulation.
    bool followRobot(Advance &advanced);

    std::shared_ptr<lang::Program> m_program;
    kb::KnowledgeBase &m_kb;
    std::unique_ptr<Robot> m_ownedRobot; // the simulated world's adapter
    Robot &m_robot;                      // the robot the plan drives
    script::ScriptedEnvironment *m_script;
    ControllerObservers m_observers;
    Subscription m_constructorObserver; // the observer given to the constructor
    Options m_options;
    kb::InferenceEngine m_inference;
    respond::PlanResponder m_responder;
    lang::ActionClasses m_classes;
    std::vector<std::unique_ptr<PlanRun>> m_runs; // the main plan first, then the backups
    exec::InterpreterObservers m_interpreterObservers;

    double m_time = 0.0;
    double m_lastReaction = 0.0;
    long long m_step = 0;
    bool m_started = false;
    bool m_interrupted = false;
    std::vector<exec::Signal> m_operator; // the operator's inputs for the next reaction
    std::map<std::string, Running> m_running;
    std::set<std::string> m_awaitingConfirm;
    std::vector<std::string> m_interruptedActions;
    std::size_t m_firingsReported = 0;
    std::optional<std::string> m_error;
};

} // namespace yalta::control
