// NaN and infinity stop a run with an error naming where, when and what: the pedal
// learner's tables (runner/following/training.cpp) and a gridworld learner's tables
// (runner/gridworld/experiment.cpp). The physics of a car-following segment is checked in
// its environment (tests/sim/car/pedal_env_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>

#include "config/scenario.h"
#include "core/numerical_error.h"
#include "runner/following/experiment.h"
#include "runner/following/training.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

config::FollowingScenario following(const std::string& extra) {
  const std::string text = "mode = \"car_following\"\nseed = 5\n" + extra;
  return std::get<config::FollowingScenario>(config::load_scenario_text(text, "guard.toml", kScenarios, {}).spec);
}

// No scenario file reaches an infinite table: the loader caps every number at 1e300 and
// the updates (2)-(3) are convex combinations, so G, L and Q grow at most linearly (from
// 1e300 to the largest double takes ~1e8 updates of one entry). These tests set the
// values past the loader, at the API.
TEST(TableGuard, PedalLearnerOverflowNamesTheDecisionAndTime) {
  // Rewards of 1.7e308 with no discount: one rewarded decision sets G to ~1.7e307, and r + G(s') passes the largest double (1.797e308) as soon as a
  // rewarded decision bootstraps from such a state. Pinned from the run (deterministic for
  // the seed).
  auto s = following("[simulation]\ntrain_duration_s = 120\n[learner]\ngamma = 1\n");
  s.reward.reward = 1.7e308;
  const auto population = following_population(s);
  try {
    (void)train_pedal(s, population[0]);
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "pedal learner, decision 9, t = 23.033 s: table G at state 58, action 0 is inf");
  }
}

config::GridScenario grid(const std::string& extra) {
  const std::string text = "mode = \"gridworld\"\nseed = 3\n[world]\nmap = \"maps/corridors16.txt\"\n" + extra;
  return std::get<config::GridScenario>(config::load_scenario_text(text, "guard.toml", kScenarios, {}).spec);
}

std::string grid_error(const config::GridScenario& s, int threads) {
  ExperimentOptions o;
  o.threads = threads;
  try {
    (void)run_grid_experiment(s, o);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(TableGuard, GridworldOverflowNamesLearnerWorldEpochAndEntry) {
  // A step reward of 1.7e308: the first update sets G to about 8.5e307, the next one that
  // bootstraps from it adds 1.7e308 + 0.95 x 8.5e307, past the largest double.
  auto s = grid("[learner]\nalgorithms = [\"satisficing\", \"greedy\"]\n"
                "[experiment]\nlearners = 3\nepochs = 20\ntest_every = 10\n");
  s.rewards.step = 1.7e308;
  // Every learner overflows in its first epoch; the run reports learner 0 of the first
  // algorithm whatever the thread count (runner/pool/worker_pool.h; tested on its own there).
  const std::string expected = "satisficing, world 0, learner 0, epoch 0: table G at state 181, action 2 is inf";
  EXPECT_EQ(grid_error(s, 1), expected);
  EXPECT_EQ(grid_error(s, 2), expected);
}

}  // namespace
}  // namespace satsim::runner
