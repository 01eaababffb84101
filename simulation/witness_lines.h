#pragma once

#include "simulation/simulation_job.h"

#include <QString>
#include <QStringList>

namespace yalta::simulation {

// One line on how the simulation ended, for the view's status: "completed at 45 s after
// 60 reactions", "explored 3 executions: a good execution exists", ...
QString outcomeSummary(const SimulationOutcome &outcome);

// What the view lists below the chart: with --explore's search, the witness's choices
// (alternative -> branch, and the durations that mattered) or, without one, each explored
// execution's deciding choices and why it failed; for a plain run, its precondition
// failures and what stopped it.
QStringList witnessLines(const SimulationOutcome &outcome);

} // namespace yalta::simulation
