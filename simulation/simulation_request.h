#pragma once

#include "lang/program.h"
#include "script/environment_script.h"
#include "sim/sim_options.h"
#include "util/result.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace yalta::editor {
class PlanDocument;
}

namespace yalta::simulation {

// What the user chose in the Simulation view, as `yalta simulate` takes it (cli.md).
struct SimulationSettings {
    sim::DurationMode durations = sim::DurationMode::Mid;
    std::string worldPath;  // empty: the embedded world
    std::string scriptPath; // empty: no script
    bool explore = false;
    long long budget = 10'000;
};

// Everything one simulation needs, owned: its own copy of the plan, the world as JSON and
// the parsed script, so that the worker thread shares nothing with the document.
struct SimulationRequest {
    std::shared_ptr<lang::Program> program;
    nlohmann::json world;
    std::optional<script::EnvironmentScript> script;
    sim::SimOptions options;
    bool explore = false;
    long long budget = 10'000;
};

// Reads and checks what a simulation of the document needs, as the CLI does: the plan
// free of errors and not a checkpoint, a readable and valid world file, a readable and
// well-formed script, a budget of at least 1. The error says why not, with the file and
// its position where there is one.
Result<SimulationRequest> prepareSimulation(const editor::PlanDocument &document,
                                            const SimulationSettings &settings);

} // namespace yalta::simulation
