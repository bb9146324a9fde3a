#include "runner/gridworld/converged_to.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "runner/gridworld/outputs.h"

namespace satsim::runner {
namespace {

AlgorithmResult result(double reached, int worlds_converged, double epoch) {
  AlgorithmResult r;
  r.algorithm = learner::Algorithm::Softmax;
  r.steady_reached_fraction = reached;
  r.worlds_converged = worlds_converged;
  r.convergence_epoch_mean = worlds_converged > 0 ? epoch : -1;
  return r;
}

TEST(ConvergedTo, GoalOnlyWhenTheSteadyStateReachesItInHalfTheTrials) {
  // The case: softmax and greedy "converge at epoch 500" reaching the goal 5 % and 0 %.
  EXPECT_EQ(converged_to(result(0.05, 1, 500)), std::optional<std::string>("no goal"));
  EXPECT_EQ(converged_to(result(0.0, 1, 500)), std::optional<std::string>("no goal"));
  EXPECT_EQ(converged_to(result(0.5, 1, 500)), std::optional<std::string>("goal"));  // the threshold counts as goal
  EXPECT_EQ(converged_to(result(0.49, 2, 500)), std::optional<std::string>("no goal"));
  EXPECT_EQ(converged_to(result(1.0, 0, 0)), std::nullopt) << "never converged";
}

TEST(ConvergedTo, TheEpochIsNeverPrintedWithoutTheReachedFraction) {
  EXPECT_EQ(convergence_text(result(0.05, 1, 500)), "converged at epoch 500 to no goal (reached 0.05)");
  EXPECT_EQ(convergence_text(result(0.97, 1, 1250)), "converged at epoch 1250 to goal (reached 0.97)");
  EXPECT_EQ(convergence_text(result(0.17, 0, 0)), "never converged (reached 0.17)");
}

TEST(ConvergedTo, SummaryJsonSaysWhatEachAlgorithmConvergedTo) {
  const auto spec = config::load_scenario(std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios/default.toml").spec;
  const auto& s = std::get<config::GridScenario>(spec);
  const auto j = nlohmann::json::parse(gridworld_summary_json(s, {result(0.05, 1, 500), result(0.2, 0, 0)}));
  EXPECT_EQ(j["goal_reached_threshold"], 0.5);
  EXPECT_EQ(j["algorithms"][0]["converged_to"], "no goal");
  EXPECT_EQ(j["algorithms"][0]["convergence_epoch"], 500.0);
  EXPECT_TRUE(j["algorithms"][1]["converged_to"].is_null());
  EXPECT_TRUE(j["algorithms"][1]["convergence_epoch"].is_null());
}

}  // namespace
}  // namespace satsim::runner
