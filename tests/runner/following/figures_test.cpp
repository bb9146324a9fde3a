#include "runner/following/figures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "config/scenario.h"
#include "runner/following/outputs.h"
#include "tests/runner/following/short_scenario.h"
#include "runner/stats/statistics.h"
#include "sim/car/step_log.h"

namespace satsim::runner {
namespace {

config::FollowingScenario load(const std::vector<config::Override>& ov = {}) { return test::short_scenario(ov); }

// The suite's scenario and run, made once, on first use.
class FollowingFigures : public test::ScenarioSuite<[] { return load(); }> {
 protected:
  static const FollowingResult& result() {
    static const FollowingResult kept(run_following(scenario(), {}));
    return kept;
  }
};

TEST_F(FollowingFigures, TrainingCurveHasAPointPerWindowOfShares) {
  const auto log = car::parse_step_csv(result().training->log_csv, "train.csv");
  const render::LineChart c = training_curve_chart(scenario(), log, 3);
  ASSERT_EQ(c.series.size(), 3u);
  for (const auto& s : c.series) {
    ASSERT_EQ(s.x.size(), 4u);  // 120 s in 30 s windows
    EXPECT_DOUBLE_EQ(s.x[0], 0.25);  // the first window's middle, in minutes
    for (double y : s.y) EXPECT_TRUE(y >= 0.0 && y <= 1.0);
  }
  // The force-on share of a window is the share of its logged rows with an action.
  double forced = 0, n = 0;
  for (const auto& rec : log)
    if (rec.time_s < kTrainingWindow_s) n += 1, forced += rec.action != 0 ? 1 : 0;
  EXPECT_DOUBLE_EQ(c.series[2].y[0], forced / n);
  EXPECT_NE(c.title.find("3 collision steps"), std::string::npos);
}

TEST_F(FollowingFigures, PolicyMapShowsTheTestPolicyAndVisits) {
  const render::PolicyMap m = policy_map(scenario(), result());
  EXPECT_EQ(m.row_edges.size(), 8u);
  EXPECT_EQ(m.col_edges.front(), scenario().learner.sensors.inverse_ttc_edges_per_s.front());
  EXPECT_EQ(m.action, std::vector<int>(result().policy.actions().begin(), result().policy.actions().end()));
  ASSERT_EQ(m.visited.size(), 81u);
  for (std::size_t i = 0; i < 81; ++i) EXPECT_EQ(m.visited[i], result().training->visits[i] > 0);
  ASSERT_EQ(m.mu_a.size(), 3u);
  EXPECT_EQ(m.action_names[0], "none (0 N)");
}

TEST_F(FollowingFigures, DangerTimeHasEverySubjectAndTheMeanWithItsInterval) {
  const render::LineChart c = danger_time_chart(scenario(), result());
  ASSERT_EQ(c.categories.size(), 4u);
  EXPECT_EQ(c.categories.back(), "mean");
  std::vector<double> passive;
  for (const SubjectResult& sr : result().subjects) passive.push_back(sr.passive.danger_fraction * sr.passive.duration_s);
  const SampleSummary s = summarize(passive);
  const render::ChartSeries& p = c.series[1];
  EXPECT_DOUBLE_EQ(p.y.back(), s.mean);
  EXPECT_NEAR(p.hi.back() - p.lo.back(), 2 * s.ci95, 1e-12);
  EXPECT_EQ(p.lo[0], p.hi[0]);  // one segment per subject: no interval
}

TEST_F(FollowingFigures, RunWritesThemWithAReportAndTheKeyTurnsThemOff) {
  const OutputSet out = following_outputs(scenario(), result());
  for (const char* f : {kTrainingCurveFigure, kPolicyMapFigure, kDangerTimeFigure}) {
    ASSERT_TRUE(out.contains(f)) << f;
    EXPECT_EQ(out.files().at(f).substr(1, 3), "PNG");
    EXPECT_NE(out.files().at("report.md").find(std::string("](") + f + ")"), std::string::npos) << f;
  }
  config::FollowingScenario off = scenario();
  off.output.figures = false;
  const OutputSet none = following_outputs(off, result());
  EXPECT_FALSE(none.contains(kPolicyMapFigure));
  EXPECT_TRUE(none.contains("report.md"));
}

TEST_F(FollowingFigures, SameBytesOnTwoThreads) {
  FollowingOptions two;
  two.threads = 2;
  const FollowingResult r2 = run_following(scenario(), two);
  const auto a = following_figures(scenario(), result()), b = following_figures(scenario(), r2);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_TRUE(a == b);
}

}  // namespace
}  // namespace satsim::runner
