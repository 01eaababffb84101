#pragma once

#include "lang/program.h"
#include "script/environment_script.h"
#include "sim/decision_log.h"
#include "sim/sim_options.h"
#include "sim/simulation_result.h"
#include "util/result.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace yalta::sim {

// One simulated execution with the choices it made.
struct Execution {
    SimulationResult result;
    std::vector<Decision> decisions; // every choice, in the order made
    std::size_t decisive = 0;        // the first `decisive` choices alone decided how it ended
};

// The temporal simulation of a checked plan (cli.md `yalta simulate`, report §2.1.3):
// holds the plan, the initial world and the script, and runs executions of them, each
// from the initial state with its own knowledge base. Copies nothing between runs, so
// runs are independent and reproducible from their choices.
class Simulator {
public:
    Simulator(std::shared_ptr<lang::Program> program,
              nlohmann::json world,
              std::optional<script::EnvironmentScript> script,
              SimOptions options);

    // The initial world must be a valid world file (the CLI reads it once to say so); an
    // error is a script line's ("LINE:COL: message") or the world's.
    Result<Execution> run(std::vector<int> choices = {}) const;
    const SimOptions &options() const { return m_options; }

private:
    std::shared_ptr<lang::Program> m_program;
    nlohmann::json m_world;
    std::optional<script::EnvironmentScript> m_script;
    SimOptions m_options;
};

} // namespace yalta::sim
