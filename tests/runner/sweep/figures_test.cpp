#include "runner/sweep/figures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runner/stats/statistics.h"

namespace satsim::runner {
namespace {

SweepFigureSpec spec() {
  SweepFigureSpec s;
  s.axes = {"world.rc", "world.random.obstacles"};
  s.unit = "one world of one run";
  s.panels = {{"path", "path length (steps)", {{"", 0}}}, {"pair", "share", {{"haptic", 1}, {"passive", 2}}}};
  return s;
}

// rc 0.6 / 0.99 x obstacles 2 / 6, two algorithms, metric 0 = a known function of the cell.
std::vector<SweepUnit> units() {
  std::vector<SweepUnit> u;
  for (const char* rc : {"0.6", "0.99"})
    for (const char* obstacles : {"2", "6"})
      for (const char* algorithm : {"satisficing", "softmax"})
        for (int seed = 0; seed < 3; ++seed)
          u.push_back({{rc, obstacles}, algorithm,
                       {std::string(rc) == "0.6" ? 30.0 + seed : 10.0 + seed, 0.1 * seed,
                        seed == 2 ? std::nan("") : 0.5}});
  return u;
}

TEST(SweepFigures, NamesComeFromTheAxis) {
  EXPECT_EQ(sweep_figure_name("world.rc"), "pictures/by_world_rc.png");
  EXPECT_EQ(sweep_figure_name("learner.algorithms"), "pictures/by_learner_algorithms.png");
}

TEST(SweepFigures, EachPointIsTheMeanOfItsUnitsWithTheirInterval) {
  const render::LineChart c = sweep_panel_chart(spec(), spec().panels[0], 0, units());
  EXPECT_EQ(c.categories, (std::vector<std::string>{"0.6", "0.99"}));
  EXPECT_EQ(c.x_label, "world.rc");
  ASSERT_EQ(c.series.size(), 2u);
  EXPECT_EQ(c.series[0].label, "satisficing");
  // rc 0.6, satisficing: 30, 31, 32 for each obstacle count, pooled.
  const SampleSummary s = summarize(std::vector<double>{30, 31, 32, 30, 31, 32});
  EXPECT_DOUBLE_EQ(c.series[0].y[0], s.mean);
  EXPECT_NEAR(c.series[0].hi[0] - c.series[0].lo[0], 2 * s.ci95, 1e-12);
  EXPECT_DOUBLE_EQ(c.series[0].y[1], 11.0);
  EXPECT_NE(c.note.find("one world of one run"), std::string::npos);
}

TEST(SweepFigures, PanelSeriesSplitByMetricAndUndefinedValuesAreLeftOut) {
  const render::LineChart c = sweep_panel_chart(spec(), spec().panels[1], 1, units());
  ASSERT_EQ(c.series.size(), 4u);  // two algorithms x haptic, passive
  EXPECT_EQ(c.series[1].label, "satisficing, passive");
  EXPECT_DOUBLE_EQ(c.series[1].y[0], 0.5);  // the NaN of seed 2 is not a zero
  EXPECT_DOUBLE_EQ(c.series[1].lo[0], 0.5);
}

TEST(SweepFigures, OnePicturePerAxisWithTheSameBytesEachTime) {
  const auto a = sweep_figures("tiny", spec(), units());
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(a.count("pictures/by_world_rc.png"));
  EXPECT_EQ(a.at("pictures/by_world_rc.png").substr(1, 3), "PNG");
  EXPECT_TRUE(a == sweep_figures("tiny", spec(), units()));
  const std::string md = sweep_figures_md(a, "");
  EXPECT_NE(md.find("](pictures/by_world_random_obstacles.png)"), std::string::npos);
  EXPECT_NE(sweep_figures_md({}, "no OSMesa").find("Not drawn: no OSMesa"), std::string::npos);
}

}  // namespace
}  // namespace satsim::runner
