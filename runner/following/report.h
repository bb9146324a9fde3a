#pragma once
// report.md of a car-following run: what ran, the key results with their intervals
// (danger time haptic against passive across subjects, the Wilcoxon test, training
// counts) and links to every figure and picture of the run.

#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "runner/following/experiment.h"

namespace satsim::runner {

// `pictures` are the run's picture files (names relative to the output folder, in order).
std::string following_report_md(const config::FollowingScenario& s, const FollowingResult& r,
                                const std::vector<std::string>& pictures);

}  // namespace satsim::runner
