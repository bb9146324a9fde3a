#include "runner/gridworld/experiment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/scenario.h"
#include "runner/gridworld/outputs.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

config::GridScenario small(const std::vector<config::Override>& extra = {}) {
  std::vector<config::Override> ov = {{"experiment.learners", "6"}, {"experiment.epochs", "600"}};
  ov.insert(ov.end(), extra.begin(), extra.end());
  return std::get<config::GridScenario>(config::load_scenario(kScenarios / "gridworld/figure1.toml", ov).spec);
}

TEST(GridExperiment, SameBytesOnOneAndTwoThreads) {
  const auto s = small({{"learner.algorithms", "[\"satisficing\", \"softmax\", \"greedy\"]"}});
  ExperimentOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_grid_experiment(s, one);
  const auto b = run_grid_experiment(s, two);
  EXPECT_EQ(curve_csv(a), curve_csv(b));
  EXPECT_EQ(worlds_csv(a), worlds_csv(b));
  const auto oa = gridworld_outputs(s, a), ob = gridworld_outputs(s, b);
  EXPECT_EQ(oa.files().at("tables/satisficing.tables"), ob.files().at("tables/satisficing.tables"));
}

TEST(GridExperiment, DifferentSeedsGiveDifferentCurves) {
  const auto a = run_grid_experiment(small(), {});
  const auto b = run_grid_experiment(small({{"seed", "8"}}), {});
  EXPECT_NE(curve_csv(a), curve_csv(b));
}

TEST(GridExperiment, CurveHasATestPointEveryHundredEpochs) {
  const auto r = run_grid_experiment(small(), {});
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].curve.size(), 6u);
  EXPECT_EQ(r[0].curve.front().epoch, 100);
  EXPECT_EQ(r[0].curve.back().epoch, 600);
  for (const auto& c : r[0].curve) {
    EXPECT_GE(c.reached_fraction, 0.0);
    EXPECT_LE(c.reached_fraction, 1.0);
    EXPECT_GE(c.path_length_mean, 6.0);  // figure1 shortest path: 6 moves
    EXPECT_GE(c.exploration_set_mean, 1.0);
    EXPECT_LE(c.exploration_set_mean, 4.0);
  }
}

TEST(GridExperiment, SatisficingLearnsTheFigure1WorldWithoutSlip) {
  // rc = 1: no slip, so a learned satisficing policy walks a short path with no collision.
  const auto r = run_grid_experiment(small({{"world.rc", "1.0"}, {"experiment.epochs", "2000"}}), {});
  EXPECT_EQ(r[0].steady_reached_fraction, 1.0);
  EXPECT_LT(r[0].steady_path_length, 12.0);
  EXPECT_LT(r[0].steady_collisions, 0.5);
}

TEST(GridExperiment, TestTrialsCappedCountAsNotReached) {
  // A test cap below the shortest path (6) can never reach the goal.
  const auto r = run_grid_experiment(small({{"experiment.test_step_cap", "5"}}), {});
  for (const auto& c : r[0].curve) {
    EXPECT_EQ(c.reached_fraction, 0.0);
    EXPECT_EQ(c.path_length_mean, 5.0);
  }
  // 6 learners x 600 / 100 test points: every one of the 36 trials stopped by the cap.
  EXPECT_EQ(r[0].test_trials, 36u);
  EXPECT_EQ(r[0].capped_test_trials, 36u);
}

TEST(GridExperiment, UncappedTrialsAreCountedAsSuchAndTheCountIsExact) {
  // rc = 1 and 2000 epochs: satisficing reaches the goal on (almost) every test trial, and
  // the count of capped trials is the count of test points where the goal was not reached.
  const auto r = run_grid_experiment(small({{"world.rc", "1.0"}, {"experiment.epochs", "2000"}}), {});
  EXPECT_EQ(r[0].test_trials, 120u);  // 6 learners x 20 test points
  double not_reached = 0;
  for (const auto& c : r[0].curve) not_reached += 6.0 * (1.0 - c.reached_fraction);
  EXPECT_EQ(static_cast<double>(r[0].capped_test_trials), std::round(not_reached));
  EXPECT_LT(r[0].capped_test_trials, 120u);
}

TEST(GridExperiment, SteadyIntervalsAreTheTIntervalAcrossLearners) {
  // Two learners: the half-width is t(0.975, 1) sd / sqrt(2) with sd = |a - b| / sqrt(2),
  // so 12.7062 |a - b| / 2, where a and b are each learner's mean over its 6 test points.
  const auto s = small({{"experiment.learners", "2"}});
  const auto r = run_grid_experiment(s, {});
  const auto worlds = build_worlds(s);
  double path[2], coll[2];
  for (int k = 0; k < 2; ++k) {
    const LearnerTrace t = run_learner(learner::Algorithm::Satisficing, worlds[0], s, learner_seed(s.seed, 0, k));
    ASSERT_EQ(t.path_length.size(), 6u);
    path[k] = coll[k] = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      path[k] += t.path_length[i] / 6.0;
      coll[k] += t.collisions[i] / 6.0;
    }
  }
  EXPECT_NE(path[0], path[1]);
  EXPECT_NEAR(r[0].steady_path_length_ci95, 12.7062 * std::abs(path[0] - path[1]) / 2.0, 1e-3);
  EXPECT_NEAR(r[0].steady_collisions_ci95, 12.7062 * std::abs(coll[0] - coll[1]) / 2.0, 1e-3);
  EXPECT_NEAR(r[0].steady_path_length, (path[0] + path[1]) / 2.0, 1e-9);
}

TEST(GridExperiment, RandomWorldsAreDrawnFromTheSeed) {
  auto s = std::get<config::GridScenario>(
      config::load_scenario(kScenarios / "gridworld/random_worlds.toml", {{"world.random.worlds", "3"}}).spec);
  const auto a = build_worlds(s), b = build_worlds(s);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].map().cells, b[0].map().cells);
  EXPECT_NE(a[0].map().cells, a[1].map().cells);
}

}  // namespace
}  // namespace satsim::runner
