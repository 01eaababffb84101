// The controller's part of a checkpoint (semantics.md §8, control.md §6): beside the main
// plan's residual term and context, `(controller ...)` holds what the controller keeps
// between reactions — its clock and step, the answers and operator inputs queued for the
// next reaction, the running actions (class, parameters, start time, on the robot or
// halted there, late raised), the starts awaiting confirmation, the actions an interrupt
// stopped, and each active rule's memory of its last value (its rising edge depends on
// it). With the KB and world restored beside it, the run continues exactly.
#include "control/controller.h"
#include "exec/sexpr_codec.h"

#include <algorithm>

namespace yalta::control {

using exec::formExpr;
using exec::isForm;
using exec::numberExpr;
using exec::placeOf;
using exec::stringExpr;
using lang::SExpr;

namespace {

SExpr signalsExpr(const char *head, const std::vector<exec::Signal> &signals) {
    std::vector<SExpr> items;
    for (const exec::Signal &s : signals)
        items.push_back(exec::signalExpr(s));
    return formExpr(head, std::move(items));
}

Result<std::vector<exec::Signal>> signalsFrom(const SExpr &form) {
    std::vector<exec::Signal> signals;
    for (std::size_t i = 1; i < form.items.size(); ++i) {
        Result<exec::Signal> s = exec::signalFromExpr(form.items[i]);
        if (!s)
            return Result<std::vector<exec::Signal>>::failure(s.error());
        if (exec::isOutput(s.value().kind))
            return Result<std::vector<exec::Signal>>::failure(placeOf(form.items[i])
                                                              + "an output is no queued input");
        signals.push_back(std::move(s).value());
    }
    return Result<std::vector<exec::Signal>>::success(std::move(signals));
}

SExpr namesExpr(const char *head, const std::vector<std::string> &names) {
    std::vector<SExpr> items;
    for (const std::string &n : names)
        items.push_back(stringExpr(n));
    return formExpr(head, std::move(items));
}

Result<std::vector<std::string>> namesFrom(const SExpr &form) {
    std::vector<std::string> names;
    for (std::size_t i = 1; i < form.items.size(); ++i) {
        Result<std::string> n = exec::atomText(form.items[i], "an action name");
        if (!n)
            return Result<std::vector<std::string>>::failure(n.error());
        names.push_back(std::move(n).value());
    }
    return Result<std::vector<std::string>>::success(std::move(names));
}

// (FLAG) forms in a list, as a set of flags.
bool hasFlag(const SExpr &form, const char *flag, std::size_t from) {
    for (std::size_t i = from; i < form.items.size(); ++i)
        if (form.items[i].kind == SExpr::Kind::Symbol && form.items[i].text == flag)
            return true;
    return false;
}

} // namespace

Result<lang::Program> Controller::checkpoint(std::vector<SExpr> extra) const {
    for (std::size_t i = 1; i < m_runs.size(); ++i)
        if (!m_runs[i]->interpreter->completed())
            return Result<lang::Program>::failure("the backup plan " + m_runs[i]->backup
                                                  + " is running: a checkpoint holds the main "
                                                    "plan only");
    std::vector<SExpr> state{formExpr("step", {numberExpr(static_cast<double>(m_step))}),
                             signalsExpr("inputs", m_runs.front()->inputs),
                             signalsExpr("operator", m_operator)};
    for (const auto &[action, running] : m_running) {
        std::vector<SExpr> items{stringExpr(action), stringExpr(running.cls->name.text),
                                 numberExpr(running.startedAt), exec::paramsExpr(running.params)};
        if (running.lateRaised)
            items.push_back(exec::symbolExpr("late"));
        if (running.onRobot)
            items.push_back(exec::symbolExpr("robot"));
        if (running.halted)
            items.push_back(exec::symbolExpr("halted"));
        if (running.ranBeforeTrap)
            items.push_back(formExpr("trapped-after", {numberExpr(*running.ranBeforeTrap)}));
        state.push_back(formExpr("running", std::move(items)));
    }
    state.push_back(namesExpr("confirm", {m_awaitingConfirm.begin(), m_awaitingConfirm.end()}));
    state.push_back(namesExpr("interrupted", m_interruptedActions));
    if (m_interrupted)
        state.push_back(formExpr("paused"));
    for (const kb::InferenceEngine::RuleMemory &m : m_inference.memory())
        state.push_back(
            formExpr("rule", {stringExpr(m.rule), stringExpr(m.action), exec::valueExpr(m.wasTrue),
                              exec::valueExpr(m.wasError)}));
    extra.insert(extra.begin(), formExpr("time", {numberExpr(m_time)}));
    extra.push_back(formExpr("controller", std::move(state)));
    return Result<lang::Program>::success(
        m_runs.front()->interpreter->checkpoint(std::move(extra)));
}

Result<std::unique_ptr<Controller>> Controller::resume(std::shared_ptr<lang::Program> checkpoint,
                                                       kb::KnowledgeBase &kb,
                                                       world::World &world,
                                                       script::ScriptedEnvironment *script,
                                                       ControllerObserver &observer,
                                                       Options options,
                                                       exec::ResumeMode mode) {
    using Failure = Result<std::unique_ptr<Controller>>;
    Result<std::unique_ptr<exec::Interpreter>> interpreter =
        exec::Interpreter::resume(checkpoint, mode);
    if (!interpreter)
        return Failure::failure(interpreter.error());
    std::unique_ptr<Controller> controller(
        new Controller(checkpoint, kb, world, script, observer, options));
    controller->m_runs.front()->interpreter = std::move(interpreter).value();
    controller->connectObservers(*controller->m_runs.front());
    controller->m_step = controller->interpreter().step();
    const SExpr *state = nullptr;
    for (const SExpr &item : checkpoint->checkpoint->items) {
        if (isForm(item, "controller"))
            state = &item;
        if (isForm(item, "time") && item.items.size() == 2) {
            Result<double> t = exec::numberOf(item.items[1], "a time");
            if (!t || t.value() < 0)
                return Failure::failure(t ? placeOf(item) + "a time is 0 or more" : t.error());
            controller->m_time = t.value();
            controller->m_lastReaction = t.value();
        }
    }
    kb.setTime(controller->m_time);
    if (mode == exec::ResumeMode::Exact) {
        if (!state)
            return Failure::failure(std::to_string(checkpoint->checkpoint->pos.line) + ":"
                                    + std::to_string(checkpoint->checkpoint->pos.column)
                                    + ": the checkpoint holds no (controller ...) state: it "
                                      "was not written by a run against a world");
        Status restored = controller->restoreState(*state);
        if (!restored)
            return Failure::failure(restored.error());
    }
    return Failure::success(std::move(controller));
}

Status Controller::restoreState(const SExpr &state) {
    std::vector<kb::InferenceEngine::RuleMemory> memory;
    std::vector<std::string> activation; // actions in the order their rules became active
    for (std::size_t i = 1; i < state.items.size(); ++i) {
        const SExpr &item = state.items[i];
        if (isForm(item, "paused") && item.items.size() == 1) {
            m_interrupted = true;
        } else if (isForm(item, "step") && item.items.size() == 2) {
            Result<long long> step = exec::integerOf(item.items[1], "a step");
            if (!step || step.value() < 0)
                return Status::failure(step ? placeOf(item) + "a step is 0 or more" : step.error());
            m_step = step.value();
        } else if (isForm(item, "inputs") || isForm(item, "operator")) {
            Result<std::vector<exec::Signal>> signals = signalsFrom(item);
            if (!signals)
                return Status::failure(signals.error());
            (isForm(item, "inputs") ? m_runs.front()->inputs : m_operator) = signals.value();
        } else if (isForm(item, "running") && item.items.size() >= 5) {
            Result<std::string> action = exec::atomText(item.items[1], "an action path");
            Result<std::string> cls = exec::atomText(item.items[2], "a class name");
            Result<double> started = exec::numberOf(item.items[3], "a start time");
            Result<expr::Params> params = exec::paramsFromExpr(item.items[4]);
            if (!action || !cls || !started || !params)
                return Status::failure(!action    ? action.error()
                                       : !cls     ? cls.error()
                                       : !started ? started.error()
                                                  : params.error());
            const lang::ClassDecl *decl = m_classes.classOf(action.value());
            if (!decl || decl->name.text != cls.value())
                return Status::failure(placeOf(item) + "'" + action.value()
                                       + "' is no running instance of class " + cls.value());
            Running &running = m_running[action.value()];
            running = Running{decl,
                              params.value(),
                              started.value(),
                              hasFlag(item, "late", 5),
                              hasFlag(item, "robot", 5),
                              hasFlag(item, "halted", 5),
                              m_runs.front().get(),
                              std::nullopt};
            for (std::size_t f = 5; f < item.items.size(); ++f) {
                if (!isForm(item.items[f], "trapped-after") || item.items[f].items.size() != 2)
                    continue;
                Result<double> ran = exec::numberOf(item.items[f].items[1], "a run time");
                if (!ran)
                    return Status::failure(ran.error());
                running.ranBeforeTrap = ran.value();
            }
        } else if (isForm(item, "confirm") || isForm(item, "interrupted")) {
            Result<std::vector<std::string>> names = namesFrom(item);
            if (!names)
                return Status::failure(names.error());
            if (isForm(item, "confirm"))
                m_awaitingConfirm.insert(names.value().begin(), names.value().end());
            else
                m_interruptedActions = names.value();
        } else if (isForm(item, "rule") && item.items.size() == 5) {
            Result<std::string> rule = exec::atomText(item.items[1], "a rule name");
            Result<std::string> action = exec::atomText(item.items[2], "an action path");
            Result<expr::Value> wasTrue = exec::valueFromExpr(item.items[3]);
            Result<expr::Value> wasError = exec::valueFromExpr(item.items[4]);
            const bool *t = wasTrue ? std::get_if<bool>(&wasTrue.value()) : nullptr;
            const bool *e = wasError ? std::get_if<bool>(&wasError.value()) : nullptr;
            if (!rule || !action || !t || !e)
                return Status::failure(placeOf(item)
                                       + "expected (rule NAME ACTION WAS-TRUE WAS-ERROR)");
            memory.push_back({action.value(), rule.value(), *t, *e});
            if (!action.value().empty()
                && std::find(activation.begin(), activation.end(), action.value())
                       == activation.end())
                activation.push_back(action.value());
        } else {
            return Status::failure(placeOf(item)
                                   + "expected (step N), (inputs ...), (operator ...), "
                                     "(running ...), (confirm ...), (interrupted ...), (paused) "
                                     "or (rule ...)");
        }
    }
    // A checkpoint before the first reaction (--stop-at-step 0) still has it to come.
    m_started = m_step > 0;
    m_runs.front()->started = m_step > 0;
    // The rules become active again in the order they did, then remember their values.
    for (const std::string &action : activation) {
        auto it = m_running.find(action);
        if (it == m_running.end())
            return Status::failure(placeOf(state) + "rules of '" + action
                                   + "' are active but it is not running");
        m_inference.activate({action, it->second.cls->name.text, it->second.params});
    }
    return m_inference.restoreMemory(memory);
}

} // namespace yalta::control
