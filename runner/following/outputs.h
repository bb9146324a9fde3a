#pragma once
// The files a car-following run writes (scenarios/README.md, "Car-following outputs"):
//   summary.json          headline figures, per-subject array, timing (see following_summary_json)
//   policy.csv            81 states: bin ranges, chosen test action, mu_A and mu_R per action
//   policy.txt            the same policy as a 9 x 9 picture (headway rows, inverse-TTC columns)
//   tables/pedal.tables   learned (or tested) tables, learner/table_io.h format
//   logs/train.csv        training log; logs/subject_NN_{haptic,passive}.csv per test segment
//   population.csv        every drawn driver parameter (row 0 is the trainer)
//   scenario.toml         the effective scenario: running it alone repeats the run

#include <string>

#include "config/following_scenario.h"
#include "runner/following/experiment.h"
#include "runner/output/output_set.h"

namespace satsim::runner {

// Keys whose values depend on the wall clock (everything else is a function of the scenario).
inline constexpr const char* kTimingKeys[] = {"wall_seconds", "train_wall_seconds", "test_wall_seconds",
                                              "real_time_factor"};

std::string following_summary_json(const config::FollowingScenario& s, const FollowingResult& r);
std::string policy_csv(const config::FollowingScenario& s, const FollowingResult& r);
std::string policy_txt(const config::FollowingScenario& s, const FollowingResult& r);

OutputSet following_outputs(const config::FollowingScenario& s, const FollowingResult& r);

}  // namespace satsim::runner
