// runner/mode_dispatch.h: what `satsim run` learns about a scenario of either mode without
// running it.
#include "runner/mode_dispatch.h"

#include <gtest/gtest.h>

#include "config/scenario.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

config::ScenarioSpec load(const std::string& text) {
  return config::load_scenario_text(text, "s.toml", kScenarios / "gridworld").spec;
}

TEST(ModeDispatch, GridworldProgressCountsLearners) {
  const auto spec = load("mode = \"gridworld\"\n[world]\nmap = \"../maps/figure1.txt\"\n"
                         "[learner]\nalgorithms = [\"satisficing\", \"softmax\", \"greedy\"]\n");
  EXPECT_STREQ(mode_name(spec), "gridworld");
  EXPECT_STREQ(run_progress_noun(spec), "learners");
  EXPECT_EQ(run_inputs("s.toml", spec), std::vector<std::filesystem::path>{"s.toml"});
}

TEST(ModeDispatch, CarFollowingProgressCountsSubjectsAndItsPolicyIsAnInput) {
  const auto spec = load("mode = \"car_following\"\n[phases]\nrun = \"test\"\npolicy = \"../following/policies/never.tables\"\n");
  EXPECT_STREQ(mode_name(spec), "car_following");
  EXPECT_STREQ(run_progress_noun(spec), "subjects tested");
  const auto inputs = run_inputs("s.toml", spec);
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[1].filename(), "never.tables");
}

}  // namespace
}  // namespace satsim::runner
