#include "control/embedded_run.h"

#include "control/controller.h"
#include "world/world.h"

namespace yalta::control {

RunResult runEmbedded(std::shared_ptr<lang::Program> program,
                      kb::WorldFile file,
                      ScriptedEnvironment *script,
                      const RunLimits &limits,
                      TraceWriter &trace) {
    kb::KnowledgeBase kb = std::move(file.kb);
    world::World world(kb, std::move(file.faults));
    Controller controller(std::move(program), kb, world, script, trace, {});
    RunResult result;
    auto finish = [&](Outcome outcome) {
        result.outcome = outcome;
        result.step = controller.step();
        result.time = controller.time();
        if (outcome == Outcome::ScriptError) {
            result.error = *controller.error();
            trace.flush(); // the trace so far is kept
            return result;
        }
        trace.end(outcomeName(outcome), result.step, result.time,
                  controller.interpreter().waiting(), script ? script->undelivered() : 0);
        return result;
    };
    for (;;) {
        if (controller.interpreter().completed())
            return finish(Outcome::Completed);
        std::optional<double> next = controller.nextTime();
        if (!next)
            return finish(controller.interpreter().deadlocked() ? Outcome::Deadlock
                                                                : Outcome::Stalled);
        if (limits.maxTime && *next > *limits.maxTime)
            return finish(Outcome::Limit);
        bool reacts = *next <= controller.time();
        if (reacts && controller.step() >= limits.maxSteps)
            return finish(Outcome::Limit);
        controller.advance();
        if (controller.error())
            return finish(Outcome::ScriptError);
    }
}

} // namespace yalta::control
