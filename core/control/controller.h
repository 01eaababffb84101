#pragma once

#include "control/action_classes.h"
#include "control/controller_observer.h"
#include "control/scripted_environment.h"
#include "exec/interpreter.h"
#include "kb/inference_engine.h"
#include "kb/knowledge_base.h"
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
               ScriptedEnvironment *script,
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

    const exec::Interpreter &interpreter() const { return *m_interpreter; }
    // The interpreter's per-node status and loop reports (the monitor's diagram listens).
    void setInterpreterObserver(exec::InterpreterObserver *observer) {
        m_interpreter->setObserver(observer);
    }
    long long step() const { return m_step; }
    double time() const { return m_time; }
    const std::optional<std::string> &error() const { return m_error; }
    // The actions whose start waits for the operator's confirmation (mode semi).
    const std::set<std::string> &awaitingConfirmation() const { return m_awaitingConfirm; }

    void changed(const kb::Change &change) override;

private:
    struct Running {
        const lang::ClassDecl *cls = nullptr;
        exec::Params params;
        double startedAt = 0.0;
        bool lateRaised = false;
        bool onRobot = false; // auto: the world runs its primitive
        bool halted = false;  // stopped on the robot, where back resumes it
    };

    void route(const exec::Signal &output);
    void answerAction(const exec::Signal &output);
    void start(const std::string &action, const lang::ClassDecl &cls, const exec::Params &params);
    void startOnRobot(const std::string &action);
    void stopped(const std::string &action);
    void halt(const std::string &action, const std::string &why);
    void handle(const std::vector<world::WorldEvent> &events);
    void handle(const std::vector<kb::ControlRequest> &requests);
    void reportFirings();
    void checkTiming();
    void input(exec::Signal signal) { m_pending.push_back(std::move(signal)); }
    lang::Mode modeOf(const lang::ClassDecl &cls, const exec::Params &params) const;
    bool robotBusy() const;

    std::shared_ptr<lang::Program> m_program;
    kb::KnowledgeBase &m_kb;
    world::World &m_world;
    ScriptedEnvironment *m_script;
    ControllerObserver &m_observer;
    Options m_options;
    kb::InferenceEngine m_inference;
    ActionClasses m_classes;
    std::unique_ptr<exec::Interpreter> m_interpreter;

    double m_time = 0.0;
    long long m_step = 0;
    bool m_started = false;
    bool m_interrupted = false;
    std::vector<exec::Signal> m_pending;  // the controller's answers for the next reaction
    std::vector<exec::Signal> m_operator; // the operator's inputs for the next reaction
    std::map<std::string, Running> m_running;
    std::set<std::string> m_awaitingConfirm;
    std::vector<std::string> m_interruptedActions;
    std::size_t m_firingsReported = 0;
    std::optional<std::string> m_error;
};

} // namespace yalta::control
