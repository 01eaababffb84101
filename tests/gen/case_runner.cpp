#include "case_runner.h"

#include "control/embedded_run.h"
#include "lang/analysis.h"
#include "lang/printer.h"

#include <sstream>

namespace yalta::gen {

CaseRun runCase(const RunRequest &request) {
    CaseRun r;
    lang::Analysis analysis = lang::analyze(request.plan);
    if (lang::hasErrors(analysis.diagnostics)) {
        r.error = "the plan does not check";
        return r;
    }
    Result<script::EnvironmentScript> script = script::parseEnvironmentScript(request.script);
    if (!script) {
        r.error = "script: " + script.error();
        return r;
    }
    script::ScriptedEnvironment environment(script.value());
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::RunLimits limits;
    limits.stopAtStep = request.stopAtStep;
    limits.maxSteps = 2000;
    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
    if (request.world) {
        Result<kb::WorldFile> world = kb::readWorldFile(
            request.worldText.empty() ? control::defaultWorldText() : request.worldText);
        if (!world) {
            r.error = "world: " + world.error();
            return r;
        }
        r.result = control::runEmbedded(program, std::move(world).value(), &environment, limits,
                                        trace, request.wantCheckpoint);
        r.world = r.result.worldCheckpoint.value_or("");
    } else {
        r.result =
            control::runScripted(program, environment, limits, trace, request.wantCheckpoint);
    }
    r.trace = out.str();
    if (r.result.checkpoint)
        r.checkpoint = lang::print(*r.result.checkpoint);
    return r;
}

RunRequest requestFor(const GeneratedCase &c) {
    RunRequest r;
    r.plan = c.plan;
    r.script = c.script;
    r.world = c.kind != CaseKind::Scripted;
    return r;
}

} // namespace yalta::gen
