#include "control/scripted_run.h"

#include "exec/interpreter.h"
#include "exec/sexpr_codec.h"

namespace yalta::control {

const char *outcomeName(Outcome outcome) {
    switch (outcome) {
    case Outcome::Completed:
        return "completed";
    case Outcome::Stalled:
        return "stalled";
    case Outcome::Deadlock:
        return "deadlock";
    case Outcome::Limit:
        return "limit";
    case Outcome::ScriptError:
    case Outcome::BadCheckpoint:
        return "error";
    }
    return "?";
}

namespace {

const lang::SExpr *checkpointItem(const lang::Program &program, const char *head) {
    for (const lang::SExpr &item : program.checkpoint->items)
        if (exec::isForm(item, head))
            return &item;
    return nullptr;
}

// Where a checkpoint's run stood: its time, and whether the script's progress came back.
struct Resumption {
    double time = 0.0;
    exec::ResumeMode mode = exec::ResumeMode::Recovery;
};

Result<Resumption> resumption(const lang::Program &program,
                              script::ScriptedEnvironment &environment) {
    Resumption r;
    if (const lang::SExpr *time = checkpointItem(program, "time")) {
        Result<double> t =
            time->items.size() == 2
                ? exec::numberOf(time->items[1], "a time")
                : Result<double>::failure(exec::placeOf(*time) + "expected (time T)");
        if (!t || t.value() < 0)
            return Result<Resumption>::failure(t ? exec::placeOf(*time) + "a time is 0 or more"
                                                 : t.error());
        r.time = t.value();
    }
    const lang::SExpr *script = checkpointItem(program, "script");
    if (script && environment.sameScript(*script)) {
        Status restored = environment.restore(*script);
        if (!restored)
            return Result<Resumption>::failure(restored.error());
        r.mode = exec::ResumeMode::Exact;
    }
    return Result<Resumption>::success(r);
}

} // namespace

RunResult runScripted(std::shared_ptr<lang::Program> program,
                      script::ScriptedEnvironment &environment,
                      const RunLimits &limits,
                      TraceWriter &trace,
                      bool wantCheckpoint) {
    RunResult result;
    std::unique_ptr<exec::Interpreter> interpreter;
    // An exact resume goes on where the checkpoint's loop stood: after a reaction and the
    // environment's answers to it. A fresh run, or a recovery, reacts at once.
    bool reactNow = true;
    if (program->isCheckpoint()) {
        Result<Resumption> where = resumption(*program, environment);
        if (!where) {
            result.outcome = Outcome::BadCheckpoint;
            result.error = where.error();
            return result;
        }
        Result<std::unique_ptr<exec::Interpreter>> resumed =
            exec::Interpreter::resume(program, where.value().mode);
        if (!resumed) {
            result.outcome = Outcome::BadCheckpoint;
            result.error = resumed.error();
            return result;
        }
        interpreter = std::move(resumed).value();
        result.time = where.value().time;
        result.step = interpreter->step();
        result.recovered = where.value().mode == exec::ResumeMode::Recovery;
        reactNow = result.recovered || result.step == 0;
    } else {
        interpreter = std::make_unique<exec::Interpreter>(std::move(program));
    }
    std::vector<exec::Signal> inputs;
    if (reactNow && result.step > 0)
        inputs = environment.takeDue(result.time);
    auto finish = [&](Outcome outcome) {
        result.outcome = outcome;
        if (outcome == Outcome::ScriptError) {
            trace.flush(); // the trace so far is kept
            return result;
        }
        trace.end(outcomeName(outcome), result.step, result.time, interpreter->waiting(),
                  environment.undelivered());
        if (wantCheckpoint)
            result.checkpoint = interpreter->checkpoint(
                {exec::formExpr("time", {exec::numberExpr(result.time)}), environment.progress()});
        return result;
    };
    exec::Reaction reaction; // one for the whole run: its vectors keep their room
    for (;;) {
        if (reactNow) {
            if (result.step >= limits.maxSteps
                || (limits.stopAtStep && result.step >= *limits.stopAtStep))
                return finish(Outcome::Limit);
            ++result.step;
            interpreter->react(inputs, reaction);
            trace.reaction(result.step, result.time, inputs, reaction);
            Status answered = environment.respond(reaction.outputs, result.time);
            if (!answered) {
                result.error = answered.error();
                return finish(Outcome::ScriptError);
            }
        }
        reactNow = true;
        if (interpreter->completed())
            return finish(Outcome::Completed);
        // cli.md §3: a limit ends the run at its last reaction's time, the inputs due
        // later still undelivered.
        if (result.step >= limits.maxSteps
            || (limits.stopAtStep && result.step >= *limits.stopAtStep))
            return finish(Outcome::Limit);
        double next = result.time;
        if (!interpreter->canMoveWithoutInput() && !environment.hasDue(result.time)) {
            std::optional<double> scheduled = environment.nextTime();
            if (!scheduled)
                return finish(interpreter->deadlocked() ? Outcome::Deadlock : Outcome::Stalled);
            next = *scheduled;
        }
        if (limits.maxTime && next > *limits.maxTime)
            return finish(Outcome::Limit);
        result.time = next;
        inputs = environment.takeDue(result.time);
    }
}

} // namespace yalta::control
