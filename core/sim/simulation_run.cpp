#include "sim/simulation_run.h"

#include "kb/action_scope.h"
#include "lang/printer.h"
#include "sim/alternative_branches.h"

#include <cmath>

namespace yalta::sim {

using exec::Signal;
using exec::SignalKind;

namespace {

// The first precondition of c that does not hold for these params, as the class writes
// it, and why (the inference engine said that one fails; this names it for the record).
std::pair<std::string, std::string> failingPre(const lang::ClassDecl &c,
                                               const expr::Params &params,
                                               const kb::KnowledgeBase &kb,
                                               const std::string &verdict) {
    kb::ActionScope scope(params);
    for (const lang::Expr &pre : c.pre) {
        Result<expr::Value> v = scope.evaluate(pre, kb);
        const bool *truth = v ? std::get_if<bool>(&v.value()) : nullptr;
        if (!truth || !*truth)
            return {lang::printExpr(pre), verdict};
    }
    return {"", verdict};
}

// Times in nanoseconds' worth of doubles, as the controller's clock: 0.1 + 0.2 s of
// durations end at 0.3, not 0.30000000000000004, in the records.
double onClock(double time) {
    return std::round(time * 1e9) / 1e9;
}

std::string waitingText(const std::vector<exec::Waiting> &waiting) {
    std::string text;
    for (const exec::Waiting &w : waiting) {
        if (!text.empty())
            text += ", ";
        text += w.what + " " + w.name + " (" + w.state + ")";
    }
    return text;
}

} // namespace

SimulationRun::SimulationRun(std::shared_ptr<lang::Program> program,
                             kb::WorldFile world,
                             const script::EnvironmentScript *script,
                             const SimOptions &options,
                             DecisionLog &decisions)
    : m_program(program)
    , m_world(std::move(world))
    , m_options(options)
    , m_decisions(decisions)
    , m_inference(*program, m_world.kb)
    , m_responder(m_world.kb, m_inference)
    , m_classes(*program)
    , m_timeline(m_world.kb)
    , m_interpreter(program) {
    m_responder.setObserver(options.responderObserver);
    if (script)
        m_script.emplace(*script);
    m_time = m_world.kb.time();
}

SimulationRun::~SimulationRun() = default;

Result<SimulationResult> SimulationRun::run() {
    std::vector<Signal> inputs;
    for (;;) {
        if (m_step >= m_options.maxSteps)
            return Result<SimulationResult>::success(
                finish(SimOutcome::Limit, "the step limit (" + std::to_string(m_options.maxSteps)
                                              + " reactions) was reached at time "
                                              + expr::numberText(m_time)));
        ++m_step;
        m_world.kb.setTime(m_time);
        for (const Signal &in : inputs)
            if (in.kind == SignalKind::Ralt)
                m_branches[in.subject] = in.branch;
        m_interpreter.react(inputs, m_reaction);
        for (const Signal &output : m_reaction.outputs) {
            route(output);
            if (m_error)
                return Result<SimulationResult>::failure(*m_error);
        }
        handle(m_inference.evaluate());
        scheduleEnds();
        if (m_interpreter.completed())
            return Result<SimulationResult>::success(finish(SimOutcome::Completed, ""));
        if (m_trapped)
            return Result<SimulationResult>::success(finish(SimOutcome::Trapped, *m_trapped));
        std::optional<double> next = nextTime();
        if (!next)
            return Result<SimulationResult>::success(finish(
                SimOutcome::Stalled, "nothing more can happen at time " + expr::numberText(m_time)
                                         + "; waiting: " + waitingText(m_interpreter.waiting())));
        if (m_options.maxTime && *next > *m_options.maxTime)
            return Result<SimulationResult>::success(
                finish(SimOutcome::Limit, "the time limit (" + expr::numberText(*m_options.maxTime)
                                              + " s) was reached"));
        m_time = *next;
        inputs = takeDue();
    }
}

void SimulationRun::route(const Signal &output) {
    if (m_script) {
        Result<bool> scripted = m_script->respondTo(output, m_time);
        if (!scripted) {
            m_error = scripted.error();
            return;
        }
        if (scripted.value()) {
            // A start the script answers ends when the script says: its interval opens.
            if (output.kind == SignalKind::Qact && output.word == "start")
                m_timeline.actionStarted(output.subject, m_time);
            return;
        }
    }
    switch (output.kind) {
    case SignalKind::Qval:
    case SignalKind::Qcond: {
        std::string problem; // the simulation's outcome says what failed, not an alarm
        answer(m_time, output.kind == SignalKind::Qval ? m_responder.value(output, problem)
                                                       : m_responder.condition(output, problem));
        return;
    }
    case SignalKind::Qact:
        answerAction(output);
        return;
    case SignalKind::Qalarm:
        alarm(output);
        return;
    case SignalKind::Qalt:
        alternative(output);
        return;
    default:
        return; // Qevent: only the script sends events
    }
}

void SimulationRun::answerAction(const Signal &output) {
    const std::string &path = output.subject;
    const lang::ClassDecl *cls = m_classes.classOf(path);
    if (output.word == "pre" && !cls)
        answer(m_time, m_responder.preconditions(output, cls));
    if (!cls)
        return;
    expr::Params params = output.params.value_or(expr::Params{});
    kb::ActionInstance instance{path, cls->name.text, params};
    const std::string &word = output.word;
    bool continuous = cls->kind == lang::ClassKind::Continuous;
    if (word == "pre") {
        Signal reply = m_responder.preconditions(output, cls);
        if (reply.word == "ok") {
            if (cls->kind == lang::ClassKind::Composite)
                m_timeline.actionStarted(path, m_time); // its body expands now
            answer(m_time, std::move(reply));
            return;
        }
        auto [pre, why] = failingPre(*cls, params, m_world.kb, reply.reason.value_or(""));
        m_timeline.preFailed({path, m_time, pre, why});
        m_failureRecorded[path] = m_decisions.made().size();
        answer(m_time, std::move(reply));
    } else if (word == "start") {
        m_timeline.actionStarted(path, m_time);
        m_inference.activate(instance);
        if (!continuous) {
            m_running[path] = Running{cls, 0.0, 0.0};
            m_startedNow.push_back(path);
        }
    } else if (word == "effet") {
        handle(m_responder.effects(output, *cls));
        if (!continuous) {
            m_timeline.actionEnded(path, m_time);
            m_running.erase(path);
        }
    } else if (word == "end") {
        // A continuous action stopped by the end of its par or of the plan.
        m_timeline.actionEnded(path, m_time);
        m_inference.deactivate(path);
    } else if (word == "back") {
        auto it = m_running.find(path);
        if (it == m_running.end())
            return;
        m_inference.activate(instance);
        it->second.endsAt = onClock(m_time + it->second.remaining);
        answer(it->second.endsAt, Signal::ract(path, "end"));
    }
}

void SimulationRun::alarm(const Signal &output) {
    const std::string &path = output.subject;
    // A condition's or an event's parameter that could not be evaluated: its query still
    // goes out (semantics.md §5, expressions), so nothing traps.
    if (!m_classes.classOf(path))
        return;
    if (output.word == "interrupt") {
        // Stopped: its end no longer comes by itself; back resumes what is left.
        auto it = m_running.find(path);
        if (it != m_running.end()) {
            it->second.remaining = std::max(0.0, it->second.endsAt - m_time);
            for (auto a = m_answers.begin(); a != m_answers.end(); ++a)
                if (a->second.kind == SignalKind::Ract && a->second.subject == path
                    && a->second.word == "end") {
                    m_answers.erase(a);
                    break;
                }
        }
        m_inference.deactivate(path);
        trap(path + " was stopped at time " + expr::numberText(m_time) + ": "
                 + output.reason.value_or("interrupted"),
             m_decisions.made().size());
        return;
    }
    if (output.word == "pre") {
        std::size_t decisive = m_decisions.made().size();
        auto recorded = m_failureRecorded.find(path);
        if (recorded != m_failureRecorded.end()) {
            decisive = recorded->second; // what was chosen before the check decided it
            m_failureRecorded.erase(recorded);
        } else { // a nok the script sent, or a parameter that could not be evaluated
            m_timeline.preFailed({path, m_time, output.reason.value_or(""),
                                  output.reason.value_or("precondition failed")});
        }
        trap(path + " trapped at time " + expr::numberText(m_time) + ": "
                 + output.reason.value_or("its preconditions failed"),
             decisive);
    }
}

void SimulationRun::alternative(const Signal &output) {
    int branches = alternativeBranches(*m_program, m_classes, output.subject);
    if (branches == 0)
        return; // not a checked program's alternative: it waits, and the run stalls
    Signal reply;
    reply.kind = SignalKind::Ralt;
    reply.subject = output.subject;
    reply.branch = 1;
    if (branches > 1)
        reply.branch += m_decisions.choose(DecisionKind::Branch, output.subject, branches, m_time);
    answer(m_time, std::move(reply));
}

void SimulationRun::handle(const std::vector<kb::ControlRequest> &requests) {
    // Alarms, backup plans and interrupt-all concern the operator: nothing in a symbolic
    // world answers them, so only a rule's stop and end change the run.
    for (const kb::ControlRequest &r : requests) {
        if (!m_running.count(r.action))
            continue;
        std::string by = r.rule.empty() ? "effects of " + r.action : "rule " + r.rule;
        if (r.kind == kb::RequestKind::Stop)
            answer(m_time, Signal::ract(r.action, "stop", by));
        else if (r.kind == kb::RequestKind::End)
            answer(m_time, Signal::ract(r.action, "end"));
    }
}

bool SimulationRun::somethingElseScheduled() const {
    std::size_t ends = 0;
    for (const auto &[key, signal] : m_answers)
        if (key.first > m_time)
            ++ends;
    return ends + m_startedNow.size() > 1 || (m_script && m_script->nextTime());
}

void SimulationRun::scheduleEnds() {
    // Decided once the reaction's outputs are all routed: an action's duration matters to
    // the run only when its end can fall before or after something else scheduled (in a
    // symbolic world nothing depends on the time itself), so only then is it a choice.
    bool matters = m_options.chooseDurations && somethingElseScheduled();
    for (const std::string &path : m_startedNow) {
        Running &running = m_running[path];
        double duration = simulatedDuration(*running.cls, m_options.durations);
        if (matters && hasDurationChoice(*running.cls)) {
            int bound = m_decisions.choose(DecisionKind::Duration, path, 2, m_time);
            duration =
                simulatedDuration(*running.cls, bound == 0 ? DurationMode::Min : DurationMode::Max);
        }
        running.endsAt = onClock(m_time + duration);
        answer(running.endsAt, Signal::ract(path, "end"));
    }
    m_startedNow.clear();
}

void SimulationRun::answer(double time, Signal signal) {
    m_answers.emplace(std::make_pair(time, m_order++), std::move(signal));
}

std::vector<Signal> SimulationRun::takeDue() {
    // The simulator's answers first, then the script's, as the controller orders them.
    std::vector<Signal> due;
    while (!m_answers.empty() && m_answers.begin()->first.first <= m_time) {
        due.push_back(std::move(m_answers.begin()->second));
        m_answers.erase(m_answers.begin());
    }
    if (m_script)
        for (Signal &s : m_script->takeDue(m_time))
            due.push_back(std::move(s));
    return due;
}

std::optional<double> SimulationRun::nextTime() const {
    if (m_interpreter.canMoveWithoutInput())
        return m_time;
    std::optional<double> next;
    if (!m_answers.empty())
        next = m_answers.begin()->first.first;
    if (m_script)
        if (std::optional<double> scripted = m_script->nextTime())
            if (!next || *scripted < *next)
                next = scripted;
    if (next && *next < m_time)
        next = m_time;
    return next;
}

void SimulationRun::trap(std::string why, std::size_t decisive) {
    // Unless the script answers the alarm (redo, terminate, back), the trap ends the run.
    if (m_trapped)
        return;
    m_trapped = std::move(why);
    m_decisive = decisive;
}

SimulationResult SimulationRun::finish(SimOutcome outcome, std::string detail) {
    SimulationResult result;
    result.outcome = outcome;
    result.endTime = m_time;
    result.steps = m_step;
    result.detail = std::move(detail);
    result.branches = m_branches;
    if (outcome != SimOutcome::Trapped)
        m_decisive = m_decisions.made().size();
    m_timeline.finish(m_time, result);
    return result;
}

} // namespace yalta::sim
