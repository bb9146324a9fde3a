#include "runner/gridworld/figures.h"

#include <gtest/gtest.h>

#include "config/scenario.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/report.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kSource(SATSIM_SOURCE_DIR);

config::GridScenario figure1_small() {
  return std::get<config::GridScenario>(config::load_scenario(kSource / "scenarios/gridworld/figure1.toml",
                                                              {{"experiment.learners", "4"},
                                                               {"experiment.epochs", "600"},
                                                               {"learner.algorithms", "[\"satisficing\", \"greedy\"]"}})
                                            .spec);
}

// Two algorithms, three test points; only the first converged.
std::vector<AlgorithmResult> synthetic_results() {
  AlgorithmResult a, b;
  a.algorithm = learner::Algorithm::Satisficing;
  b.algorithm = learner::Algorithm::Greedy;
  for (int i = 1; i <= 3; ++i) {
    a.curve.push_back({100 * i, 20.0 / i, 1.0, 2.0, 0.5, 0.1, 0.2, 1.0, 1.5});
    b.curve.push_back({100 * i, 30.0, 1.0, 3.0, 0.2, 0.1, 0.1, 0.0, 1.0});
  }
  a.worlds_converged = 1;
  a.convergence_epoch_mean = 200;
  return {a, b};
}

TEST(GridworldFigures, LearningCurvesHaveFourLabelledPanelsWithIntervals) {
  config::GridScenario s = figure1_small();
  const auto charts = learning_curve_charts(s, synthetic_results());
  ASSERT_EQ(charts.size(), 4u);
  for (const auto& c : charts) {
    EXPECT_FALSE(c.x_label.empty());
    EXPECT_FALSE(c.y_label.empty());
    EXPECT_FALSE(c.note.empty());  // says what the interval is, or that there is none
    ASSERT_EQ(c.series.size(), 2u);
    EXPECT_EQ(c.series[0].label, "satisficing");
    ASSERT_EQ(c.marks.size(), 1u);  // greedy never converged: no mark
    EXPECT_EQ(c.marks[0].x, 200);
  }
  // Path length: mean ± ci95 from the curve.
  EXPECT_EQ(charts[0].series[0].lo[0], 20.0 - 2.0);
  EXPECT_EQ(charts[0].series[0].hi[0], 20.0 + 2.0);
  // Reached fraction: a Wilson interval inside 0..1 that is not zero-width at 1 and 0.
  const auto& reached = charts[2].series;
  EXPECT_EQ(reached[0].hi[0], 1.0);
  EXPECT_LT(reached[0].lo[0], 1.0);
  EXPECT_EQ(reached[1].lo[0], 0.0);
  EXPECT_GT(reached[1].hi[0], 0.0);
  EXPECT_TRUE(charts[3].series[0].lo.empty());  // exploration set: no interval kept
}

TEST(GridworldFigures, RunWritesTheFigureAndAReportLinkingIt) {
  config::GridScenario s = figure1_small();
  ExperimentOptions one, two;
  two.threads = 2;
  const OutputSet a = gridworld_outputs(s, run_grid_experiment(s, one));
  const OutputSet b = gridworld_outputs(s, run_grid_experiment(s, two));
  ASSERT_TRUE(a.contains(kLearningCurvesFigure));
  EXPECT_EQ(a.files().at(kLearningCurvesFigure), b.files().at(kLearningCurvesFigure));  // thread count: same bytes
  EXPECT_EQ(a.files().at(kLearningCurvesFigure).substr(1, 3), "PNG");
  const std::string& md = a.files().at("report.md");
  EXPECT_NE(md.find("![learning curves](pictures/learning_curves.png)"), std::string::npos);
  EXPECT_NE(md.find("(pictures/satisficing_policy.png)"), std::string::npos);
  EXPECT_NE(md.find("| satisficing |"), std::string::npos);
  EXPECT_NE(md.find("| greedy |"), std::string::npos);
  EXPECT_EQ(md, b.files().at("report.md"));
}

TEST(GridworldFigures, FiguresKeyTurnsThemOff) {
  config::GridScenario s = figure1_small();
  s.figures = false;
  s.pictures = false;
  const OutputSet out = gridworld_outputs(s, run_grid_experiment(s, {}));
  EXPECT_FALSE(out.contains(kLearningCurvesFigure));
  ASSERT_TRUE(out.contains("report.md"));
  EXPECT_EQ(out.files().at("report.md").find("learning_curves.png"), std::string::npos);
}

}  // namespace
}  // namespace satsim::runner
