#include "config/gridworld_scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "config/scenario.h"
#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

GridScenario load_text(const std::string& text, const std::vector<Override>& ov = {}) {
  return std::get<GridScenario>(load_scenario_text(text, "t.toml", kScenarios, ov).spec);
}

std::string error_of(const std::string& text, const std::vector<Override>& ov = {}) {
  return test::input_error_of([&] { load_text(text, ov); });
}

const char* kMinimal = "mode = \"gridworld\"\n[world]\nmap = \"maps/figure1.txt\"\n";

TEST(GridScenario, DefaultsAreThePapers) {
  const GridScenario s = load_text(kMinimal);
  EXPECT_EQ(s.learner.gamma, 0.95);
  EXPECT_EQ(s.learner.tremble_H, 0.001);
  EXPECT_EQ(s.learner.tremble_decay, 0.999);
  EXPECT_EQ(s.learner.greedy_probability, 0.925);
  EXPECT_EQ(s.learner.alpha.kind, learner::AlphaSchedule::Kind::PaperDecay);
  EXPECT_EQ(s.rewards.goal, 1.0);
  EXPECT_EQ(s.rewards.collision, -1.0);
  EXPECT_EQ(s.rewards.step, 0.0);
  EXPECT_EQ(s.experiment.test_every, 100);
  EXPECT_EQ(s.experiment.learning_step_cap, 1000000);  // the paper's "until the goal", with a safety net
  EXPECT_EQ(s.experiment.test_step_cap, 1000000);
  EXPECT_EQ(s.algorithms, std::vector<learner::Algorithm>{learner::Algorithm::Satisficing});
  EXPECT_EQ(s.experiment.satisficing_test_rule, learner::SatisficingTestRule::Uniform);  // "randomly from S"
  EXPECT_FALSE(s.map_text.empty());
}

TEST(GridScenario, TheSatisficingTestRuleIsAChoiceWrittenToTheEffectiveScenario) {
  const GridScenario s = load_text(std::string(kMinimal) + "[experiment]\nsatisficing_test_rule = \"largest_margin\"\n");
  EXPECT_EQ(s.experiment.satisficing_test_rule, learner::SatisficingTestRule::LargestMargin);
  std::ostringstream text;
  text << grid_scenario_to_toml(s);
  EXPECT_NE(text.str().find("satisficing_test_rule = 'largest_margin'"), std::string::npos) << text.str();
  EXPECT_EQ(load_text(text.str()).experiment.satisficing_test_rule, learner::SatisficingTestRule::LargestMargin);
  EXPECT_EQ(error_of(std::string(kMinimal) + "[experiment]\nsatisficing_test_rule = \"best\"\n"),
            "t.toml:5:25: experiment.satisficing_test_rule: must be one of uniform, largest_margin, got 'best'");
}

TEST(GridScenario, EveryShippedGridworldScenarioLoads) {
  int count = 0;
  for (const auto& dir : {kScenarios, kScenarios / "gridworld", kScenarios / "paper"})
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() != ".toml") continue;
      SCOPED_TRACE(e.path().string());
      const LoadedScenario l = load_scenario(e.path());
      if (std::holds_alternative<GridScenario>(l.spec)) ++count;
    }
  EXPECT_GE(count, 6);
}

TEST(GridScenario, ACorridorTableGeneratesItsMapAndErrorsAreLocated) {
  const GridScenario s = load_text("mode = \"gridworld\"\n[world]\n[world.corridor]\njag_cells = 0\n"
                                   "corridor_positions = [2, 5]\nsize_cells = 6\n");
  EXPECT_EQ(s.map_text, "..##.G\n......\n..##..\n..##..\n......\nS.##..\n");
  EXPECT_TRUE(s.map_file.empty());
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.corridor]\ncorridor_positions = [4, 5]\n"),
            "t.toml:2:1: world.corridor: corridors at 4 and 5 overlap or touch; leave at least one row of wall "
            "between them");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.corridor]\ncorridor_positions = [4.5]\n"),
            "t.toml:3:22: world.corridor.corridor_positions: must be whole cells");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.corridor]\nwall = \"diagonal\"\n"),
            "t.toml:3:8: world.corridor.wall: must be one of vertical, horizontal, got 'diagonal'");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.corridor]\nwidth = 3\n"),
            "t.toml:3:9: world.corridor.width: unknown key");
}

TEST(GridScenario, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(""), "t.toml:1:1: mode: is required (\"gridworld\" or \"car_following\")");
  EXPECT_EQ(error_of("mode = \"grid\"\n"), "t.toml:1:8: mode: must be one of gridworld, car_following, got 'grid'");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n"),
            "t.toml:1:1: world: is required (a [world] table with map, map_text, [world.random] or [world.corridor])");
  EXPECT_EQ(error_of(std::string(kMinimal) + "rc = 1.5\n"), "t.toml:4:6: world.rc: must be in (0, 1], got 1.5");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[learner]\nalgorithms = [\"sat\"]\n"),
            "t.toml:5:14: learner.algorithms: unknown algorithm 'sat' (one of satisficing, softmax, boltzmann, "
            "epsilon_greedy, greedy, normalized_softmax, normalized_boltzmann)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[experiment]\nlearners = 0\n"),
            "t.toml:5:12: experiment.learners: must be in [1, 1000000], got 0");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[experiment]\nepochs = 50\n"),
            "t.toml:4:1: experiment.test_every: must not exceed experiment.epochs");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\nmap = \"maps/none.txt\"\n"),
            "t.toml:3:7: world.map: cannot read map file " + (kScenarios / "maps/none.txt").string() +
                ": No such file or directory");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\nmap = \"maps/figure1.txt\"\n[world.random]\nobstacles = 3\n"),
            "t.toml:2:1: world: needs exactly one of map (a file), map_text (inline), [world.random] or [world.corridor]");
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.random]\nwidth = 2\nheight = 2\nobstacles = 3\n"),
            "t.toml:5:13: world.random.obstacles: must leave the start and goal free: at most 2");
}

// One location: the file's line and column of the bad cell when the map is a multi-line
// string (its lines are the file's), else the value's, with the place in the text.
TEST(GridScenario, InlineMapErrorsHaveOneLocation) {
  const std::string bad = "unknown map character 'X'; expected '#', '.', 'S', 'G' or 'H'";
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\nmap_text = \"S..\\n..X\\n\"\n"),
            "t.toml:3:12: world.map_text: line 2, column 3 of the text: " + bad);
  // The newline right after the opening quotes is not part of the value: map line 2 is file line 5.
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\nmap_text = \"\"\"\nS..\n..X\n..G\n\"\"\"\n"),
            "t.toml:5:3: world.map_text: " + bad);
  // On the quotes' line: the map starts at file column 15 (after "map_text = '''"), so its column 3 is 17.
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\nmap_text = '''S.X\n..G'''\n"),
            "t.toml:3:17: world.map_text: " + bad);
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world]\n", {{"world.map_text", "\"S..\\n..X\\n\""}}),
            "<command line>: world.map_text: line 2, column 3 of the text: " + bad);
}

TEST(GridScenario, OverridesAreValidatedLikeTheFile) {
  EXPECT_EQ(load_text(kMinimal, {{"learner.gamma", "0.995"}}).learner.gamma, 0.995);
  EXPECT_EQ(error_of(kMinimal, {{"learner.gama", "0.995"}}), "<command line>: learner.gama: unknown key (did you mean 'gamma'?)");
  EXPECT_EQ(error_of(kMinimal, {{"learner.gamma", "2"}}), "<command line>: learner.gamma: must be in [0, 1], got 2");
  EXPECT_EQ(load_text(kMinimal, {{"learner.alpha", "0.1"}}).learner.alpha.kind,
            learner::AlphaSchedule::Kind::Constant);
}

TEST(GridScenario, EffectiveScenarioRoundTripsExactly) {
  const GridScenario s = load_text(std::string(kMinimal) +
                                   "[learner]\nalgorithms = [\"satisficing\", \"softmax\"]\ngamma = 0.995\n"
                                   "alpha = 0.1\ncaution_q = 1.25\n[rewards]\nstep = -0.01\n",
                                   {{"seed", "99"}});
  std::ostringstream first;
  first << grid_scenario_to_toml(s);
  const GridScenario again = load_text(first.str());
  std::ostringstream second;
  second << grid_scenario_to_toml(again);
  EXPECT_EQ(first.str(), second.str());
  EXPECT_EQ(again.seed, 99u);
  EXPECT_EQ(again.learner.gamma, 0.995);
  EXPECT_EQ(again.learner.caution_q, 1.25);
  EXPECT_EQ(again.rewards.step, -0.01);
  EXPECT_EQ(again.map_text, s.map_text);
}

TEST(PaperConvergenceTolerance, IsTwentyThirtyFortyPercent) {
  EXPECT_EQ(paper_convergence_tolerance(0.99), 0.2);
  EXPECT_EQ(paper_convergence_tolerance(0.9), 0.3);
  EXPECT_EQ(paper_convergence_tolerance(0.6), 0.4);
}

}  // namespace
}  // namespace satsim::config
