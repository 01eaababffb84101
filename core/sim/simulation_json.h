#pragma once

#include "sim/simulation_result.h"

#include <map>
#include <string>

namespace yalta::sim {

// The JSON of cli.md `yalta simulate`: completed, actions, facts, failures, and with
// --explore the witness (alternative -> branch), which `witness` is when given.
std::string simulationJson(const SimulationResult &result,
                           const std::map<std::string, long long> *witness);

} // namespace yalta::sim
