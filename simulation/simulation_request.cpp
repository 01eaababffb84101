#include "simulation/simulation_request.h"

#include "control/run_input_files.h"
#include "editor/large_stack_call.h"
#include "editor/plan_document.h"
#include "kb/world_file.h"

#include <algorithm>

namespace yalta::simulation {

namespace {

Result<SimulationRequest> refuse(std::string why) {
    return Result<SimulationRequest>::failure(std::move(why));
}

} // namespace

Result<SimulationRequest> prepareSimulation(const editor::PlanDocument &document,
                                            const SimulationSettings &settings) {
    if (!document.syntaxOk() || document.errorCount() > 0) {
        std::string why = "the plan has errors: fix them before simulating it";
        if (const std::string first = document.firstError(); !first.empty())
            why += " (" + first + ")";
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
        Result<script::EnvironmentScript> parsed =
            editor::onLargeStack([&] { return control::readScriptFile(settings.scriptPath); });
        if (!parsed)
            return refuse(parsed.error());
        request.script = std::move(parsed).value();
    }
    // Read once here to refuse a bad world with its reason; each execution reads its own
    // copy of the JSON.
    Result<kb::WorldFile> world =
        editor::onLargeStack([&] { return control::readWorldFileOrEmbedded(settings.worldPath); });
    if (!world)
        return refuse(world.error());
    request.world = kb::worldJson(world.value().kb, world.value().faults);
    request.program = std::make_shared<lang::Program>(document.program());
    request.options.durations = settings.durations;
    request.options.chooseDurations = settings.explore;
    request.explore = settings.explore;
    request.budget = settings.budget;
    return Result<SimulationRequest>::success(std::move(request));
}

} // namespace yalta::simulation
