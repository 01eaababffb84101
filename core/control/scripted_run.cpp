#include "control/scripted_run.h"

#include "exec/interpreter.h"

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
        return "error";
    }
    return "?";
}

RunResult runScripted(std::shared_ptr<lang::Program> program,
                      ScriptedEnvironment &environment,
                      const RunLimits &limits,
                      TraceWriter &trace) {
    exec::Interpreter interpreter(std::move(program));
    RunResult result;
    std::vector<exec::Signal> inputs;
    auto finish = [&](Outcome outcome) {
        result.outcome = outcome;
        if (outcome != Outcome::ScriptError)
            trace.end(outcomeName(outcome), result.step, result.time, interpreter.waiting(),
                      environment.undelivered());
        else
            trace.flush(); // the trace so far is kept
        return result;
    };
    for (;;) {
        if (result.step >= limits.maxSteps)
            return finish(Outcome::Limit);
        ++result.step;
        exec::Reaction reaction = interpreter.react(inputs);
        trace.reaction(result.step, result.time, inputs, reaction);
        Status answered = environment.respond(reaction.outputs, result.time);
        if (!answered) {
            result.error = answered.error();
            return finish(Outcome::ScriptError);
        }
        if (interpreter.completed())
            return finish(Outcome::Completed);
        double next = result.time;
        if (!interpreter.canMoveWithoutInput() && !environment.hasDue(result.time)) {
            std::optional<double> scheduled = environment.nextTime();
            if (!scheduled)
                return finish(interpreter.deadlocked() ? Outcome::Deadlock : Outcome::Stalled);
            next = *scheduled;
        }
        if (limits.maxTime && next > *limits.maxTime)
            return finish(Outcome::Limit);
        result.time = next;
        inputs = environment.takeDue(result.time);
    }
}

} // namespace yalta::control
