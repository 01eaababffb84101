#pragma once

#include "lang/program.h"
#include "sim/simulation_result.h"

#include <string>

namespace yalta::sim {

// The simulation chart as a standalone SVG document (report §2.1.2, cli.md --svg): a
// time axis with ticks, one Gantt row per action under its par branch's heading (bars
// for its intervals, orange and dashed when it never ended, a red cross where its preconditions
// failed), then one row per fact, a bar wherever it holds. Each row is a
// `<g class="row action|fact|group">`, so tools (and the tests) can find them.
std::string svgChart(const lang::Program &program, const SimulationResult &result);

} // namespace yalta::sim
