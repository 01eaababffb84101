#pragma once

#include "sim/simulation_result.h"

#include <string>

namespace yalta::sim {

// The records as CSV (RFC 4180 quoting), one line each, header `kind,name,start,end,detail`:
// `action` lines (detail: `running` if it never ended), `fact` lines (one per span, the
// fact's text as name), `failure` lines (start = end = the time, detail: the precondition).
std::string simulationCsv(const SimulationResult &result);

} // namespace yalta::sim
