#pragma once
// The three-cell gridworld the tests of a run's files, report and `satsim run` share
// (tests/runner/gridworld/{outputs,report,run}_test.cpp): map "S.G", rc 0.8, gamma 0.9,
// satisficing then greedy, 2 learners trained for 200 epochs, seed 3. Pictures and figures
// are off: these tests need no renderer. A test that needs another variant gives overrides,
// so what differs is written where it differs.
//
// And the made-up results of its two algorithms that the tests of its files and its report
// compute their expected text from.

#include <filesystem>
#include <variant>
#include <vector>

#include "config/scenario.h"
#include "runner/gridworld/experiment.h"

namespace satsim::test {

inline constexpr const char* kTinyScenario = R"(mode = "gridworld"
name = "tiny"
seed = 3
[world]
map_text = "S.G\n"
rc = 0.8
[learner]
algorithms = ["satisficing", "greedy"]
gamma = 0.9
[experiment]
learners = 2
epochs = 200
[output]
figures = false
pictures = false
)";

inline config::GridScenario tiny_scenario(const std::vector<config::Override>& overrides = {}) {
  return std::get<config::GridScenario>(
      config::load_scenario_text(kTinyScenario, "tiny.toml",
                                 std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios", overrides)
          .spec);
}

// Satisficing converged at epoch 150 in its one world: steady path 12.5 (+- 1.5), steady
// collisions 0.25 (+- 0.125), 75 % of its steady test trials reaching the goal; 4321 steps,
// 2 capped learning epochs, 8 test trials of which 1 capped, 0.5 s. No curve, worlds or tables.
inline runner::AlgorithmResult tiny_satisficing() {
  return {.algorithm = learner::Algorithm::Satisficing, .curve = {}, .worlds = {}, .steady_path_length = 12.5,
          .steady_collisions = 0.25, .steady_path_length_ci95 = 1.5, .steady_collisions_ci95 = 0.125,
          .steady_reached_fraction = 0.75, .convergence_epoch_mean = 150, .worlds_converged = 1, .env_steps = 4321,
          .capped_epochs = 2, .test_trials = 8, .capped_test_trials = 1, .wall_seconds = 0.5, .tables = {}};
}

// Greedy never converged: steady path 40 with no collisions and no interval, 5 % reaching
// the goal; every count and the time zero. No curve, worlds or tables.
inline runner::AlgorithmResult tiny_greedy() {
  return {.algorithm = learner::Algorithm::Greedy, .curve = {}, .worlds = {}, .steady_path_length = 40,
          .steady_reached_fraction = 0.05, .tables = {}};
}

}  // namespace satsim::test
