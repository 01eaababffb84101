#include "control/controller.h"

#include "control/world_robot.h"
#include "kb/action_instance.h"
#include "world/primitive_call.h"

#include <cmath>
#include <utility>

namespace yalta::control {

using exec::Signal;
using exec::SignalKind;

namespace {

std::string textOf(const expr::Value &value) {
    return expr::valueText(value);
}

// The clock counts in nanoseconds' worth of doubles: 0.05 s ticks summed give 1.65, not
// 1.6500000000000008, in the trace and in the alarms' deadlines.
double onClock(double time) {
    return std::round(time * 1e9) / 1e9;
}

} // namespace

Controller::Controller(std::shared_ptr<lang::Program> program,
                       kb::KnowledgeBase &kb,
                       world::World &world,
                       script::ScriptedEnvironment *script,
                       ControllerObserver &observer,
                       Options options)
    : Controller(std::move(program),
                 kb,
                 std::make_unique<WorldRobot>(world),
                 nullptr,
                 script,
                 observer,
                 options) {}

Controller::Controller(std::shared_ptr<lang::Program> program,
                       kb::KnowledgeBase &kb,
                       Robot &robot,
                       script::ScriptedEnvironment *script,
                       ControllerObserver &observer,
                       Options options)
    : Controller(std::move(program), kb, nullptr, &robot, script, observer, options) {}

Controller::Controller(std::shared_ptr<lang::Program> program,
                       kb::KnowledgeBase &kb,
                       std::unique_ptr<Robot> owned,
                       Robot *robot,
                       script::ScriptedEnvironment *script,
                       ControllerObserver &observer,
                       Options options)
    : m_program(program)
    , m_kb(kb)
    , m_ownedRobot(std::move(owned))
    , m_robot(robot ? *robot : *m_ownedRobot)
    , m_script(script)
    , m_constructorObserver(m_observers.subscribe(observer))
    , m_options(options)
    , m_inference(*program, kb)
    , m_responder(kb, m_inference)
    , m_classes(*program) {
    auto main = std::make_unique<PlanRun>();
    main->program = program;
    main->interpreter = std::make_unique<exec::Interpreter>(program);
    connectObservers(*main);
    m_runs.push_back(std::move(main));
    m_kb.addObserver(this);
    m_time = m_kb.time();
    m_lastReaction = m_time;
}

Controller::~Controller() {
    m_kb.removeObserver(this);
}

void Controller::changed(const kb::Change &change) {
    m_observers.kbChanged(change);
}

void Controller::operatorEdited(const std::string &what) {
    m_observers.operatorEdit(m_time, what);
    handle(m_inference.evaluate());
    reportFirings();
}

void Controller::queueOperatorInput(Signal input) {
    m_operator.push_back(std::move(input));
}

bool Controller::robotBusy() const {
    // A halted motion waits for back, and a continuous one never ends by itself: neither
    // makes the clock tick on (a plan that waits only on them waits for the operator).
    for (const auto &[action, running] : m_running)
        if (running.onRobot && !running.halted && running.cls->kind != lang::ClassKind::Continuous
            && m_robot.isRunning(action))
            return true;
    return false;
}

std::optional<double> Controller::nextTime() const {
    if (completed() || m_error)
        return std::nullopt;
    bool inputs = !m_started || !m_operator.empty() || (m_script && m_script->hasDue(m_time));
    for (const auto &run : m_runs)
        inputs = inputs || !run->inputs.empty() || !run->started
                 || run->interpreter->canMoveWithoutInput();
    if (inputs)
        return m_time;
    if (m_interrupted)
        return std::nullopt; // the clock is paused until resume
    std::optional<double> next;
    auto consider = [&](double t) {
        if (!next || t < *next)
            next = t;
    };
    if (robotBusy())
        consider(onClock(m_time + m_options.tick));
    if (m_script)
        if (std::optional<double> scheduled = m_script->nextTime())
            consider(std::max(*scheduled, m_time));
    for (const auto &[action, running] : m_running)
        if (!running.lateRaised && !running.ranBeforeTrap && running.cls && running.cls->duration
            && std::isfinite(running.cls->duration->max))
            consider(onClock(std::max(running.startedAt + running.cls->duration->max, m_time)
                             + m_options.tick));
    return next;
}

void Controller::moveClockTo(double time) {
    const double dt = time - m_time;
    m_time = time;
    m_kb.setTime(m_time);
    handle(m_robot.tick(dt));
    handle(m_inference.tick());
    reportFirings();
    checkTiming();
}

double Controller::advanceClockTo(double t) {
    const double target = onClock(t);
    const std::optional<double> next = nextTime();
    // Only within a wait: a tick while the robot moves is advance()'s, on its grid.
    if (!next || *next <= m_time || target <= m_time || target > *next || robotBusy())
        return m_time;
    moveClockTo(target);
    return m_time;
}

bool Controller::followRobot(Advance &advanced) {
    std::optional<double> clock = m_robot.clock();
    if (!clock)
        return false;
    // The controller's clock follows the robot's, never backwards.
    double now = std::max(onClock(*clock), m_time);
    if (!m_robot.pending()) {
        std::optional<double> next = nextTime();
        if (next && *next > m_time && *next > now) {
            advanced = Advance::Waited; // not yet: the driver waits for the robot's clock
            return true;
        }
        return false;
    }
    m_time = now;
    m_kb.setTime(m_time);
    handle(m_robot.poll());
    handle(m_inference.tick());
    reportFirings();
    checkTiming();
    advanced = Advance::Waited;
    return true;
}

Controller::Advance Controller::advance() {
    Advance followed = Advance::Waited;
    if (followRobot(followed))
        return followed;
    std::optional<double> next = nextTime();
    if (!next)
        return Advance::Idle;
    if (*next > m_time) {
        // Nothing to react to now: the world and the rules move on to the next moment
        // (with a real robot, to the robot's time, which has passed it).
        std::optional<double> clock = m_robot.clock();
        moveClockTo(clock ? std::max(onClock(*clock), *next) : *next);
        return Advance::Waited;
    }
    std::vector<Signal> inputs;
    if (m_script)
        inputs = m_script->takeDue(m_time);
    for (Signal &s : m_operator) {
        if (s.kind != SignalKind::Rconfirm)
            m_observers.operatorInput(m_time, s);
        inputs.push_back(std::move(s));
    }
    m_operator.clear();
    // Each run's inputs for this reaction: the controller's answers to its last outputs,
    // then the script's and the operator's in their order. What happens from here on
    // (a confirmed start's robot events) is for the next reaction.
    std::vector<std::vector<Signal>> batches;
    for (const auto &run : m_runs)
        batches.push_back(std::exchange(run->inputs, {}));
    // Confirmations are the controller's: the robot starts what the operator confirmed.
    for (Signal &s : inputs) {
        if (s.kind != SignalKind::Rconfirm) {
            batches[runFor(s)].push_back(std::move(s));
            continue;
        }
        m_observers.operatorInput(m_time, s);
        if (m_awaitingConfirm.erase(s.subject))
            startOnRobot(s.subject);
        else
            m_observers.alarm(m_time, s.subject, "error",
                              "Rconfirm(" + s.subject + "): no start waits for a confirmation");
    }
    m_started = true;
    m_kb.setTime(m_time);
    // The main plan reacts at every reaction boundary, as it always has; a backup plan when
    // it has something to react to. A backup launched now reacts at the next boundary.
    for (std::size_t i = 0; i < batches.size() && !m_error; ++i) {
        PlanRun &run = *m_runs[i];
        bool due =
            batches.size() == 1
            || ((!run.started || !batches[i].empty() || run.interpreter->canMoveWithoutInput())
                && (!run.interpreter->completed() || !batches[i].empty()));
        if (due)
            react(run, std::move(batches[i]));
    }
    if (m_error)
        return Advance::Reacted;
    handle(m_inference.evaluate());
    reportFirings();
    return Advance::Reacted;
}

void Controller::react(PlanRun &run, std::vector<Signal> inputs) {
    run.started = true;
    ++m_step;
    m_lastReaction = m_time;
    // Taken from the run, not reacted into in place: what the outputs set off below may
    // react again (a backup launched), and that reaction must not empty this one.
    exec::Reaction reaction = std::exchange(run.room, {});
    run.interpreter->react(inputs, reaction);
    if (run.backup.empty())
        m_observers.reaction(m_step, m_time, inputs, reaction);
    else
        m_observers.backupReaction(run.backup, m_step, m_time, inputs, reaction);
    for (const Signal &output : reaction.outputs) {
        route(output, run);
        if (m_error)
            break;
    }
    run.room = std::move(reaction);
}

void Controller::route(const Signal &output, PlanRun &run) {
    if (output.kind == SignalKind::Qalarm) {
        // The controller's part, whoever answers: the operator sees the alarm, and an
        // action trapped by a stop halts on the robot (a script's answer to the alarm,
        // redo or back, then finds it halted).
        m_observers.alarm(m_time, output.subject, output.word, output.reason.value_or(""));
        if (output.word == "interrupt")
            stopped(output.subject);
    }
    if (m_script) {
        Result<bool> scripted = m_script->respondTo(output, m_time);
        if (!scripted) {
            m_error = scripted.error();
            return;
        }
        if (scripted.value())
            return; // the script's lines take precedence (cli.md --script)
    }
    switch (output.kind) {
    case SignalKind::Qval:
    case SignalKind::Qcond: {
        std::string problem;
        Signal answer = output.kind == SignalKind::Qval ? m_responder.value(output, problem)
                                                        : m_responder.condition(output, problem);
        if (!problem.empty())
            m_observers.alarm(m_time, "", "error", problem);
        run.inputs.push_back(std::move(answer));
        return;
    }
    case SignalKind::Qact:
        answerAction(output, run);
        return;
    default:
        return; // Qalt, Qevent: the operator's to answer
    }
}

void Controller::answerAction(const Signal &output, PlanRun &run) {
    const std::string &path = output.subject;
    const lang::ClassDecl *cls = m_classes.classOf(path);
    expr::Params params = output.params.value_or(expr::Params{});
    if (!cls)
        m_observers.alarm(m_time, path, "error", "no class is known for '" + path + "'");
    if (output.word == "pre") {
        run.inputs.push_back(m_responder.preconditions(output, cls));
        return;
    }
    if (!cls)
        return;
    kb::ActionInstance instance{path, cls->name.text, params};
    const std::string &word = output.word;
    if (word == "start") {
        start(path, *cls, params, run);
    } else if (word == "effet") {
        auto it = m_running.find(path);
        if (it != m_running.end() && cls->duration
            && it->second.runTime(m_time) < cls->duration->min
            && cls->kind != lang::ClassKind::Continuous)
            m_observers.alarm(m_time, path, "early",
                              "ended before its duration's minimum (" + textOf(cls->duration->min)
                                  + " s)");
        handle(m_responder.effects(output, *cls));
        if (cls->kind != lang::ClassKind::Continuous) {
            // Terminated after a stop: the motion halted on the robot is dropped.
            dropHaltedMotion(path, "terminated");
            m_running.erase(path);
        }
    } else if (word == "end") {
        // A continuous action stopped by the end of its par (Par 6) or of the plan.
        m_robot.cancel(path);
        m_observers.robot(m_time, path, "cancel", "");
        m_inference.deactivate(path);
        m_running.erase(path);
    } else if (word == "back") {
        auto it = m_running.find(path);
        if (it == m_running.end())
            return;
        m_inference.activate(instance);
        Running &running = it->second;
        if (running.ranBeforeTrap) {
            // Its clock runs again from where the stop left it.
            running.startedAt = m_time - *running.ranBeforeTrap;
            running.ranBeforeTrap.reset();
        }
        if (!running.onRobot)
            return;
        running.halted = false;
        if (m_robot.isRunning(path)) {
            m_robot.back(path);
            m_observers.robot(m_time, path, "back", "");
        } else {
            startOnRobot(path); // its primitive failed and was dropped: it starts again
        }
    }
}

lang::Mode Controller::modeOf(const lang::ClassDecl &cls, const expr::Params &params) const {
    for (const expr::Param &p : params) {
        const std::string *text = std::get_if<std::string>(&p.value);
        if (p.name != "mode" || !text)
            continue;
        if (*text == "semi")
            return lang::Mode::Semi;
        if (*text == "manual")
            return lang::Mode::Manual;
        if (*text == "auto")
            return lang::Mode::Auto;
    }
    return cls.mode.value_or(lang::Mode::Auto);
}

void Controller::start(const std::string &action,
                       const lang::ClassDecl &cls,
                       const expr::Params &params,
                       PlanRun &run) {
    auto already = m_running.find(action);
    if (cls.kind == lang::ClassKind::Continuous && already != m_running.end()
        && already->second.onRobot && m_robot.isRunning(action))
        return; // launched again by a loop while it still runs: one motion (γ is a set)
    // Redone after a stop (semantics.md §10): the robot treats the halted action as not
    // running, so the motion it left behind is dropped and the action starts afresh.
    dropHaltedMotion(action, "restarted");
    Running &running = m_running[action];
    running = Running{&cls, params, m_time, false, false, false, &run, std::nullopt};
    m_inference.activate({action, cls.name.text, params});
    switch (modeOf(cls, params)) {
    case lang::Mode::Auto:
        startOnRobot(action);
        return;
    case lang::Mode::Semi: {
        m_awaitingConfirm.insert(action);
        Signal ask;
        ask.kind = SignalKind::Qconfirm;
        ask.subject = action;
        m_observers.robot(m_time, action, "confirm", "waits for the operator's Rconfirm");
        if (m_script) {
            Result<bool> scripted = m_script->respondTo(ask, m_time);
            if (!scripted)
                m_error = scripted.error();
        }
        return;
    }
    case lang::Mode::Manual:
        // The operator drives the robot and declares the action ended or terminated.
        m_observers.robot(m_time, action, "manual", "waits for the operator's Ract(a, end)");
        return;
    }
}

void Controller::startOnRobot(const std::string &action) {
    auto it = m_running.find(action);
    if (it == m_running.end())
        return;
    Running &running = it->second;
    kb::ActionInstance instance{action, running.cls->name.text, running.params};
    Result<world::PrimitiveCall> call = world::primitiveCall(*running.cls, instance, m_kb);
    if (!call) {
        m_observers.robot(m_time, action, "fail", call.error());
        input(Signal::ract(action, "stop", call.error()));
        return;
    }
    running.onRobot = true;
    m_observers.robot(m_time, action, "start", call.value().primitive);
    handle(m_robot.start(call.value()));
}

void Controller::halt(const std::string &action, const std::string &why) {
    auto it = m_running.find(action);
    if (it == m_running.end() || it->second.halted || !m_robot.isRunning(action))
        return;
    it->second.halted = true;
    m_robot.stop(action); // at once: the motion must not go on
    m_observers.robot(m_time, action, "stop", why);
}

void Controller::stopped(const std::string &action) {
    // The action trapped on a stop: its motion halts where it is (back resumes it) and its
    // rules are no longer active.
    halt(action, "trapped");
    m_inference.deactivate(action);
    auto it = m_running.find(action);
    if (it != m_running.end() && !it->second.ranBeforeTrap)
        it->second.ranBeforeTrap = m_time - it->second.startedAt; // lateness pauses
}

void Controller::dropHaltedMotion(const std::string &action, const std::string &why) {
    auto it = m_running.find(action);
    if (it == m_running.end() || !it->second.halted || !m_robot.isRunning(action))
        return;
    m_robot.cancel(action);
    m_observers.robot(m_time, action, "cancel", why);
}

void Controller::handle(const std::vector<world::WorldEvent> &events) {
    for (const world::WorldEvent &e : events) {
        switch (e.kind) {
        case world::WorldEventKind::Ended:
            m_observers.robot(m_time, e.action, "end", "");
            input(Signal::ract(e.action, "end"));
            break;
        case world::WorldEventKind::Failed:
            m_observers.robot(m_time, e.action, "fail", e.reason);
            input(Signal::ract(e.action, "stop", e.reason));
            break;
        case world::WorldEventKind::Fault:
            m_observers.robot(m_time, e.action, "fault", e.reason);
            break;
        case world::WorldEventKind::Feedback:
            m_observers.robot(m_time, e.action, "feedback", e.reason);
            break;
        case world::WorldEventKind::Alarm:
            m_observers.alarm(m_time, e.action, "robot", e.reason);
            break;
        case world::WorldEventKind::Link:
            m_observers.robot(m_time, e.action, "link", e.reason);
            break;
        }
    }
}

void Controller::handle(const std::vector<kb::ControlRequest> &requests) {
    for (const kb::ControlRequest &r : requests) {
        std::string by = r.rule.empty() ? "effects of " + r.action : "rule " + r.rule;
        switch (r.kind) {
        case kb::RequestKind::Alarm:
            m_observers.alarm(m_time, r.action, "rule", r.text);
            break;
        case kb::RequestKind::Stop:
            if (m_running.count(r.action)) {
                halt(r.action, by);
                input(Signal::ract(r.action, "stop", by));
            }
            break;
        case kb::RequestKind::End:
            if (m_running.count(r.action))
                input(Signal::ract(r.action, "end"));
            break;
        case kb::RequestKind::Backup:
            launchBackup(r.text, by);
            break;
        case kb::RequestKind::Interrupt:
            m_observers.alarm(m_time, r.action, "interrupt", by + " interrupts the plan");
            interruptAll();
            break;
        }
    }
}

void Controller::reportFirings() {
    const std::vector<kb::RuleFiring> &firings = m_inference.firings();
    for (; m_firingsReported < firings.size(); ++m_firingsReported)
        m_observers.ruleFired(firings[m_firingsReported]);
}

void Controller::checkTiming() {
    for (auto &[action, running] : m_running) {
        if (running.lateRaised || running.ranBeforeTrap || !running.cls || !running.cls->duration
            || running.runTime(m_time) <= running.cls->duration->max)
            continue;
        running.lateRaised = true;
        std::string reason = "running longer than its duration's maximum ("
                             + textOf(running.cls->duration->max) + " s)";
        m_observers.alarm(m_time, action, "late", reason);
        if (m_script) {
            Signal late;
            late.kind = SignalKind::Qalarm;
            late.subject = action;
            late.word = "late";
            late.reason = reason;
            Result<bool> scripted = m_script->respondTo(late, m_time);
            if (!scripted)
                m_error = scripted.error();
        }
    }
}

void Controller::interruptAll() {
    for (const auto &[action, running] : m_running) {
        if (!running.cls || running.cls->kind != lang::ClassKind::Atomic
            || m_awaitingConfirm.count(action))
            continue;
        halt(action, "interrupt all");
        queueOperatorInput(Signal::ract(action, "stop", "interrupt all"));
        m_interruptedActions.push_back(action);
    }
    m_interrupted = true;
}

void Controller::resumeAll() {
    for (const std::string &action : m_interruptedActions)
        queueOperatorInput(Signal::ract(action, "back"));
    m_interruptedActions.clear();
    m_interrupted = false;
}

} // namespace yalta::control
