#include "render/time_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

TEST(TimeSeries, StripHasTheDocumentedSizeAndMatchesGolden) {
  const auto recs = test::synthetic_episode();
  TimeSeriesOptions opt;
  opt.width_px = 640;
  opt.panel_height_px = 60;
  EXPECT_EQ(time_series_height_px(opt), 8 + 4 * 60 + 3 * 10 + 26);
  Renderer r(16, 16);
  const Image im = render_time_series(r, recs, opt);
  EXPECT_EQ(im.width_px, 640);
  EXPECT_EQ(im.height_px, time_series_height_px(opt));
  const test::GoldenResult g = test::compare_golden(im, "time_series_640.png");
  EXPECT_TRUE(g.ok) << g.message;
}

TEST(TimeSeries, CollisionIsMarkedAtItsTime) {
  const auto recs = test::synthetic_episode();  // collision from 12.5 s, axis 0..20 s
  TimeSeriesOptions opt;
  opt.width_px = 78 + 400 + 16;  // plot area 400 px wide: 20 px per second
  Renderer r(16, 16);
  const Image im = render_time_series(r, recs, opt);
  const int x = 78 + 250;  // 12.5 s
  const int y = 8 + opt.panel_height_px / 2;
  EXPECT_EQ(im.at(x, y), (Rgba8{150, 0, 140, 255}));
  EXPECT_NE(im.at(78 + 150, y), (Rgba8{150, 0, 140, 255}));
}

}  // namespace
}  // namespace satsim::render

namespace satsim::render {
namespace {

TEST(TimeSeries, NonFiniteValuesDoNotBreakTheStrip) {
  auto recs = test::synthetic_episode();
  recs[50].inverse_ttc_per_s = std::numeric_limits<double>::infinity();
  recs[51].headway_s = std::numeric_limits<double>::quiet_NaN();
  TimeSeriesOptions opt;
  opt.width_px = 400;
  Renderer r(16, 16);
  const Image im = render_time_series(r, recs, opt);
  EXPECT_EQ(im.width_px, 400);
  EXPECT_EQ(im.at(0, 0), (Rgba8{250, 250, 250, 255}));
}

}  // namespace
}  // namespace satsim::render

namespace satsim::render {
namespace {

TEST(TimeSeries, HeadwayAxisGrowsToTheDataAndMarksWhatIsOffScale) {
  auto recs = test::synthetic_episode();  // headway 2.0 falling to 0.5 s
  for (std::size_t i = 0; i < 50; ++i) recs[i].headway_s = 5.6;   // 0..4.9 s: above the 4 s default scale
  recs[60].headway_s = 25.0;                                       // above the 10 s cap: clipped
  TimeSeriesOptions opt;
  opt.width_px = 78 + 400 + 16;  // 20 px per second
  Renderer r(16, 16);
  const Image im = render_time_series(r, recs, opt);
  // Axis 0..10 s now (the cap): 5.6 s sits at 56 % of the panel, not on its top edge.
  const int y_top = 8, h = opt.panel_height_px;
  const int x = 78 + 40;  // 2 s
  const int y_expected = y_top + h - static_cast<int>(std::lround(5.6 / 10.0 * h));
  bool line_found = false;
  for (int dy = -2; dy <= 2; ++dy) line_found |= im.at(x, y_expected + dy) == Rgba8{30, 90, 200, 255};
  EXPECT_TRUE(line_found);
  // The clipped sample at 6.0 s gets a red mark just above the panel; an unclipped one does not.
  EXPECT_EQ(im.at(78 + 120, y_top - 3), (Rgba8{200, 0, 0, 255}));
  EXPECT_NE(im.at(78 + 40, y_top - 3), (Rgba8{200, 0, 0, 255}));
}

}  // namespace
}  // namespace satsim::render
