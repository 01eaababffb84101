#include "sim/simulator.h"

#include "kb/world_file.h"
#include "sim/simulation_run.h"

namespace yalta::sim {

Simulator::Simulator(std::shared_ptr<lang::Program> program,
                     nlohmann::json world,
                     std::optional<script::EnvironmentScript> script,
                     SimOptions options)
    : m_program(std::move(program))
    , m_world(std::move(world))
    , m_script(std::move(script))
    , m_options(options) {}

Result<Execution> Simulator::run(std::vector<int> choices) const {
    // A knowledge base cannot be copied: each run reads its own from the parsed world.
    Result<kb::WorldFile> world = kb::readWorldJson(m_world);
    if (!world)
        return Result<Execution>::failure("world: " + world.error());
    DecisionLog decisions(std::move(choices));
    SimulationRun run(m_program, std::move(world).value(), m_script ? &*m_script : nullptr,
                      m_options, decisions);
    Result<SimulationResult> result = run.run();
    if (!result)
        return Result<Execution>::failure(result.error());
    return Result<Execution>::success(
        Execution{std::move(result).value(), decisions.made(), run.decisiveChoices()});
}

} // namespace yalta::sim
