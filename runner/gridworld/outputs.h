#pragma once
// The files a gridworld run writes (documented in the README, "Outputs"):
//   curve.csv      a row per algorithm and test point, pooled over learners and worlds
//   worlds.csv     a row per algorithm and world: steady state and convergence epoch
//   summary.json   one object per algorithm (see gridworld_summary_json)
//   tables/*.tables  learned tables (learner/table_io.h format)
//   pictures/*.png   policy arrows with a test trial, and value heat maps (runner/gridworld/pictures.h)
//   pictures/learning_curves.png  the curves against epoch (runner/gridworld/figures.h)
//   report.md      what ran, key results with intervals, links to the figures (runner/gridworld/report.h)
//   scenario.toml  the effective scenario: running it alone repeats the run

#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "runner/gridworld/experiment.h"
#include "runner/output/output_set.h"

namespace satsim::runner {

std::string curve_csv(const std::vector<AlgorithmResult>& results);
std::string worlds_csv(const std::vector<AlgorithmResult>& results);
std::string gridworld_summary_json(const config::GridScenario& s, const std::vector<AlgorithmResult>& results);

// Every output of a finished gridworld run.
OutputSet gridworld_outputs(const config::GridScenario& s, const std::vector<AlgorithmResult>& results);

}  // namespace satsim::runner
