// report.md of a gridworld run (runner/gridworld/report.h), by hand: the whole page of a small
// made-up result, the counts of a random-worlds run, and the order of the figure and picture links.

#include "runner/gridworld/report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/scenario.h"
#include "runner/gridworld/figures.h"
#include "tests/runner/gridworld/tiny_scenario.h"

namespace satsim::runner {
namespace {

using test::tiny_greedy;
using test::tiny_scenario;

// Converged in its one world (test::tiny_satisficing(): steady path 12.5 +- 1.5, collisions
// 0.25 +- 0.125, 75 % reached, epoch 150), reaching the goal at every learner's last test trial.
AlgorithmResult satisficing() {
  AlgorithmResult r = test::tiny_satisficing();
  r.curve = {{100, 30, 0, 5, 1, 0, 0.5, 0.5, 2}, {200, 20.5, 0, 2, 0.5, 0, 0.2, 1, 1.5}};
  return r;
}

TEST(GridworldReport, ThePageOfASmallRunByHand) {
  // Intervals are mean (mean - half … mean + half); the last test's reached fraction has the
  // Wilson interval of 2 of 2 learners: 34.2 % … 100 %.
  EXPECT_EQ(gridworld_report_md(tiny_scenario(), {satisficing(), tiny_greedy()}, {}),
            "# tiny\n\n"
            "Gridworld run, seed 3: one fixed map (inline in `scenario.toml`), rc = 0.8 (probability the intended "
            "move happens), γ = 0.9; 2 learners per world trained for 200 learning epochs, a test trial every 100 "
            "epochs. The effective scenario is `scenario.toml`; every number below is in `summary.json` and "
            "`curve.csv`.\n\n"
            "## Results\n\n"
            "Steady state: the mean of the last 10 test points of the curve pooled over all 2 learners, with the 95 % "
            "interval of that mean across learners (Student t; each learner's own steady state is one sample). Last "
            "test point: the mean with its 95 % interval (Student t over learners; Wilson for the reached "
            "fraction).\n\n"
            "| algorithm | steady path length (steps) | steady collisions | steady reached | convergence epoch | "
            "last test: path length | last test: collisions | last test: reached |\n"
            "|---|---|---|---|---|---|---|---|\n"
            "| satisficing | 12.5 (11 … 14) | 0.25 (0.125 … 0.375) | 75 % | 150 (1 of 1 worlds) | "
            "20.5 (18.5 … 22.5) | 0.5 (0.3 … 0.7) | 100 % (34.2 % … 100 %) |\n"
            "| greedy | 40 (40 … 40) | 0 (0 … 0) | 5 % | never | – | – | – |\n"
            "\nA convergence epoch says when the curve settled, not that it settled on reaching the goal: read it "
            "with the reached fraction.\n\n"
            "## Figures\n\n"
            "None: `[output] figures` and `[output] pictures` are off.\n");
}

TEST(GridworldReport, RandomWorldsCountEveryWorldsLearners) {
  config::GridScenario s = tiny_scenario();
  s.random_world = true;
  s.worlds = 3;
  AlgorithmResult r = satisficing();
  r.worlds_converged = 2;
  r.convergence_epoch_mean = 1234.6;  // a mean over worlds: four significant digits
  r.curve.back().reached_fraction = 0.5;
  const std::string md = gridworld_report_md(s, {r}, {});
  EXPECT_NE(md.find("Gridworld run, seed 3: 3 random worlds, rc = 0.8"), std::string::npos) << md;
  EXPECT_NE(md.find("pooled over all 6 learners"), std::string::npos) << md;  // 2 learners in each of 3 worlds
  EXPECT_NE(md.find("| 1235 (2 of 3 worlds) |"), std::string::npos) << md;
  // Wilson over the 6 learners' last test trials, 3 of which reached the goal.
  EXPECT_NE(md.find("| 50 % (18.8 % … 81.2 %) |\n"), std::string::npos) << md;
}

TEST(GridworldReport, TheLearningCurvesAreShownFirstAndEveryOtherPictureIsLinked) {
  const std::vector<std::string> pictures = {"pictures/satisficing_policy.png", kLearningCurvesFigure,
                                             "pictures/satisficing_values.png"};
  const std::string md = gridworld_report_md(tiny_scenario(), {satisficing()}, pictures);
  const std::string figures = md.substr(md.find("## Figures\n\n"));
  EXPECT_EQ(figures,
            "## Figures\n\n"
            "![learning curves](pictures/learning_curves.png)\n\n"
            "- [pictures/satisficing_policy.png](pictures/satisficing_policy.png)\n"
            "- [pictures/satisficing_values.png](pictures/satisficing_values.png)\n");
}

}  // namespace
}  // namespace satsim::runner
