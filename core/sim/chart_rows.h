#pragma once

#include "lang/program.h"
#include "sim/simulation_result.h"

#include <string>
#include <utility>
#include <vector>

namespace yalta::sim {

// One row of the simulation chart (report §2.1.2).
struct ChartRow {
    enum class Kind { Group, Action, Fact };
    Kind kind = Kind::Action;
    std::string label;
    int depth = 0; // an action's composite nesting (`cm.go` is 1), for indentation
    std::vector<std::pair<double, double>> bars;
    bool unfinished = false;      // an action still running or trapped at the end
    std::vector<double> failures; // times its preconditions failed
};

// The chart's rows: the actions grouped by the par branch their top-level instance runs
// in (a Group row heads each group), each group in order of first start, an action's
// runs in one row; then, under a `facts` heading, one row per fact.
std::vector<ChartRow> chartRows(const lang::Program &program, const SimulationResult &result);

} // namespace yalta::sim
