#include "control/embedded_run.h"

#include "control/controller.h"
#include "control/world_checkpoint.h"
#include "world/world.h"

namespace yalta::control {

RunResult runEmbedded(std::shared_ptr<lang::Program> program,
                      kb::WorldFile file,
                      script::ScriptedEnvironment *script,
                      const RunLimits &limits,
                      TraceWriter &trace,
                      bool wantCheckpoint) {
    kb::KnowledgeBase kb = std::move(file.kb);
    const std::vector<kb::FaultSpec> faults = file.faults;
    world::World world(kb, std::move(file.faults));
    RunResult result;
    std::unique_ptr<Controller> resumed;
    if (program->isCheckpoint()) {
        Result<exec::ResumeMode> mode = prepareResume(*program, file, world, script);
        Result<std::unique_ptr<Controller>> controller =
            mode ? Controller::resume(program, kb, world, script, trace, {}, mode.value())
                 : Result<std::unique_ptr<Controller>>::failure(mode.error());
        if (!controller) {
            result.outcome = Outcome::BadCheckpoint;
            result.error = controller.error();
            return result;
        }
        resumed = std::move(controller).value();
        result.recovered = mode.value() == exec::ResumeMode::Recovery;
    } else {
        resumed = std::make_unique<Controller>(std::move(program), kb, world, script, trace,
                                               Controller::Options{});
    }
    Controller &controller = *resumed;
    auto finish = [&](Outcome outcome) {
        result.outcome = outcome;
        result.step = controller.step();
        result.time = controller.lastReactionTime();
        if (outcome == Outcome::ScriptError) {
            result.error = *controller.error();
            trace.flush(); // the trace so far is kept
            return result;
        }
        trace.end(outcomeName(outcome), result.step, result.time, controller.waiting(),
                  script ? script->undelivered() : 0);
        if (wantCheckpoint) {
            std::vector<lang::SExpr> extra;
            if (script)
                extra.push_back(script->progress());
            Result<lang::Program> checkpoint = controller.checkpoint(std::move(extra));
            if (!checkpoint) {
                result.checkpointError = checkpoint.error();
                return result;
            }
            result.checkpoint = std::move(checkpoint).value();
            result.worldCheckpoint = checkpointWorldText(kb, faults, world);
        }
        return result;
    };
    for (;;) {
        if (controller.completed())
            return finish(Outcome::Completed);
        // cli.md §3: a limit ends the run at its last reaction's time, before the clock
        // or the script moves on.
        if (controller.step() >= limits.maxSteps
            || (limits.stopAtStep && controller.step() >= *limits.stopAtStep))
            return finish(Outcome::Limit);
        std::optional<double> next = controller.nextTime();
        if (!next)
            return finish(controller.interpreter().deadlocked() ? Outcome::Deadlock
                                                                : Outcome::Stalled);
        if (limits.maxTime && *next > *limits.maxTime)
            return finish(Outcome::Limit);
        controller.advance();
        if (controller.error())
            return finish(Outcome::ScriptError);
    }
}

} // namespace yalta::control
