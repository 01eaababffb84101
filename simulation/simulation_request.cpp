#include "simulation/simulation_request.h"

#include "control/embedded_run.h"
#include "editor/plan_document.h"
#include "kb/world_file.h"
#include "util/files.h"
#include "util/located_error.h"

#include <algorithm>

namespace yalta::simulation {

namespace {

Result<SimulationRequest> refuse(std::string why) {
    return Result<SimulationRequest>::failure(std::move(why));
}

} // namespace

Result<SimulationRequest> prepareSimulation(const editor::PlanDocument &document,
                                            const SimulationSettings &settings) {
    const std::string name = document.displayName().toStdString();
    if (!document.syntaxOk() || document.errorCount() > 0) {
        const lang::Diagnostics &all = document.diagnostics();
        auto first = std::find_if(all.begin(), all.end(), [](const lang::Diagnostic &d) {
            return d.severity == lang::Severity::Error;
        });
        std::string why = "the plan has errors: fix them before simulating it";
        if (first != all.end())
            why += " (" + lang::formatDiagnostic(name, *first) + ")";
        return refuse(why);
    }
    if (!document.program().plan)
        return refuse("the document has no plan to simulate");
    if (document.program().isCheckpoint())
        return refuse("a checkpoint is not simulated: a simulation runs a plan from its start");
    if (settings.budget < 1)
        return refuse("the budget needs at least 1 execution");

    SimulationRequest request;
    if (!settings.scriptPath.empty()) {
        Result<std::string> text = readFile(settings.scriptPath);
        if (!text)
            return refuse(text.error());
        Result<control::EnvironmentScript> parsed = control::parseEnvironmentScript(text.value());
        if (!parsed)
            return refuse(locatedError(settings.scriptPath, parsed.error()));
        request.script = std::move(parsed).value();
    }
    Result<std::string> worldText = settings.worldPath.empty()
                                        ? Result<std::string>::success(control::defaultWorldText())
                                        : readFile(settings.worldPath);
    if (!worldText)
        return refuse(worldText.error());
    // Read once here to refuse a bad world with its reason; each execution reads its own
    // copy of the JSON.
    Result<kb::WorldFile> world = kb::readWorldFile(worldText.value());
    if (!world)
        return refuse(
            (settings.worldPath.empty() ? std::string("the embedded world") : settings.worldPath)
            + ": error: " + world.error());
    request.world = kb::worldJson(world.value().kb, world.value().faults);
    request.program = std::make_shared<lang::Program>(document.program());
    request.options.durations = settings.durations;
    request.options.chooseDurations = settings.explore;
    request.explore = settings.explore;
    request.budget = settings.budget;
    return Result<SimulationRequest>::success(std::move(request));
}

} // namespace yalta::simulation
