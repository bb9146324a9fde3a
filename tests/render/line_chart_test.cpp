#include "render/line_chart.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

constexpr ChartArea kArea{0, 0, 640, 360};

// Pixel of chart coordinates (x, y) inside the plot of `c` drawn into kArea.
std::pair<int, int> pixel(const LineChart& c, double x0, double x1, double x, double y) {
  const ChartArea p = plot_area(c, kArea);
  const auto [y0, y1] = chart_y_range(c);
  return {static_cast<int>(p.x + (x - x0) / (x1 - x0) * p.w), static_cast<int>(p.y + p.h - (y - y0) / (y1 - y0) * p.h)};
}

Image draw(const LineChart& c) {
  Renderer r(16, 16);
  return render_chart_grid(r, {c}, 1, kArea.w, kArea.h);
}

TEST(LineChart, YRangeIncludesIntervalsAndZeroUnlessFixed) {
  LineChart c = test::sample_line_chart();
  const auto [lo, hi] = chart_y_range(c);
  EXPECT_LT(lo, 0.0);   // the band reaches -1
  EXPECT_GT(hi, 11.0);  // ... and 11
  c.y_min = 0.0;
  c.y_max = 1.0;
  EXPECT_EQ(chart_y_range(c), std::make_pair(0.0, 1.0));
}

TEST(LineChart, LineBandAndMarkAreWhereTheDataSay) {
  const LineChart c = test::sample_line_chart();
  const Image im = draw(c);
  // The rising line at x = 50 passes y = 5: its colour there, the band half a unit above it.
  const auto [lx, ly] = pixel(c, 0, 100, 55, 5.5);
  EXPECT_EQ(im.at(lx, ly), series_color(0));
  const auto [bx, by] = pixel(c, 0, 100, 55, 6.2);
  const Rgba8 band = im.at(bx, by);
  EXPECT_NE(band, (Rgba8{255, 255, 255}));  // shaded
  EXPECT_GT(band.r, series_color(0).r);     // lighter than the line: translucent
  // Outside the band (y = 9 at x = 30 is more than 1 above the line's 3): not shaded by it.
  const auto [ox, oy] = pixel(c, 0, 100, 25, 9.0);
  EXPECT_NE(im.at(ox, oy), band);
  // The dashed mark at x = 40 crosses the middle of the plot in the series' colour somewhere.
  const auto [mx, my] = pixel(c, 0, 100, 40, 6.0);
  bool found = false;
  for (int dy = -6; dy <= 6 && !found; ++dy)
    for (int dx = -1; dx <= 1; ++dx) found |= im.at(mx + dx, my + dy) == series_color(0);
  EXPECT_TRUE(found);
}

TEST(LineChart, MatchesGoldenImages) {
  const test::GoldenResult line = test::compare_golden(draw(test::sample_line_chart()), "line_chart_640.png");
  EXPECT_TRUE(line.ok) << line.message;
  const test::GoldenResult cat = test::compare_golden(draw(test::sample_category_chart()), "category_chart_640.png");
  EXPECT_TRUE(cat.ok) << cat.message;
}

TEST(LineChart, CategoryPointsSitSideBySideWithTheirBars) {
  const LineChart c = test::sample_category_chart();
  const Image im = draw(c);
  // Category b (x = 1): both series at y = 2, the first left of centre, the second right.
  const auto [cx, cy] = pixel(c, -0.5, 2.5, 1.0, 2.0);
  bool left = false, right = false;
  for (int dx = 2; dx <= 12; ++dx) {
    left |= im.at(cx - dx, cy) == series_color(0);
    right |= im.at(cx + dx, cy) == series_color(1);
  }
  EXPECT_TRUE(left);
  EXPECT_TRUE(right);
}

TEST(LineChart, RejectsMismatchedSeries) {
  LineChart c = test::sample_line_chart();
  c.series[0].lo.pop_back();
  Renderer r(16, 16);
  EXPECT_THROW(render_chart_grid(r, {c}, 1, 640, 360), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::render
