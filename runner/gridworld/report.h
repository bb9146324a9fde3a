#pragma once
// report.md of a gridworld run: a page a person reads instead of the CSVs — what ran, the
// key results with their intervals, and a link to every figure and picture of the run.
// Its bytes depend on the effective scenario and the results only (not on the map file's
// path, which a resumed run, reading the map inline from its checkpoint, does not know).

#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {

// `pictures` are the run's picture files (names relative to the output folder, in order).
std::string gridworld_report_md(const config::GridScenario& s, const std::vector<AlgorithmResult>& results,
                                const std::vector<std::string>& pictures);

}  // namespace satsim::runner
