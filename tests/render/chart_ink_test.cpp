// render/chart_ink.h: the inks are opaque and stand out from the paper, and the line chart,
// the policy map and the time series draw with them, so a run's figures read as one set.
#include "render/chart_ink.h"

#include <gtest/gtest.h>

#include "render/line_chart.h"
#include "render/policy_map.h"
#include "render/time_series.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

// Whether some pixel of rows y0 .. y1 - 1 is exactly `ink` (text: the glyphs' solid cores).
bool row_band_has(const Image& im, int y0, int y1, Rgba8 ink) {
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < im.width_px; ++x)
      if (im.at(x, y) == ink) return true;
  return false;
}

TEST(ChartInk, InksAreOpaqueAndStandOutFromThePaper) {
  // Painted, not blended: an ink looks the same whatever lies under it.
  for (const Rgba8 c : {ink::kPaper, ink::kAxis, ink::kLabel, ink::kNote}) EXPECT_EQ(c.a, 255);
  EXPECT_EQ(ink::kPaper, (Rgba8{255, 255, 255, 255}));
  for (const Rgba8 c : {ink::kAxis, ink::kLabel, ink::kNote}) EXPECT_NE(c, ink::kPaper);
}

TEST(ChartInk, TheLineChartDrawsWithThem) {
  const LineChart c = test::sample_line_chart();
  Renderer r(16, 16);
  const Image im = render_chart_grid(r, {c}, 1, 640, 360);
  const ChartArea p = plot_area(c, {0, 0, 640, 360});  // {62, 46, 552, 264}
  EXPECT_EQ(im.at(1, 1), ink::kPaper);
  EXPECT_EQ(im.at(p.x + 30, p.y + 3), ink::kPaper);      // the plot area, above the data
  EXPECT_EQ(im.at(p.x - 1, p.y + p.h / 2), ink::kAxis);  // the plot's frame
  EXPECT_EQ(im.at(p.x, p.y + p.h + 2), ink::kAxis);      // the tick at x = 0 below it
  EXPECT_TRUE(row_band_has(im, 0, 24, ink::kLabel));     // the title, on its baseline at 18
  EXPECT_TRUE(row_band_has(im, 340, 360, ink::kNote));   // the note, on its baseline at 356
}

TEST(ChartInk, ThePolicyMapDrawsWithThem) {
  const PolicyMap m = test::sample_policy_map();
  Renderer r(16, 16);
  const Image im = render_policy_map(r, m);
  EXPECT_EQ(im.at(1, 1), ink::kPaper);
  const PolicyCell c = policy_cell(m, 0, 0);
  EXPECT_EQ(im.at(c.x + c.size, c.y + c.size / 2), ink::kPaper);  // bins parted by the page showing through
  EXPECT_EQ(im.at(c.x - 1, c.y + c.size / 2), ink::kLabel);       // the map's frame
  EXPECT_EQ(im.at(96, 40), ink::kNote);                           // the first legend swatch's outline, at (96, 34)
  EXPECT_TRUE(row_band_has(im, 0, 26, ink::kLabel));              // the title, on its baseline at 20
}

TEST(ChartInk, TheTimeSeriesPlotsOnThePaperWithThem) {
  TimeSeriesOptions opt;
  opt.width_px = 640;
  Renderer r(16, 16);
  const Image im = render_time_series(r, test::synthetic_episode(), opt);
  // The first panel's plot starts at (78, 8): its frame one pixel outside, its title left of it.
  EXPECT_EQ(im.at(80, 12), ink::kPaper);  // its plot area, above the headway curve
  EXPECT_EQ(im.at(77, 8 + opt.panel_height_px / 2), ink::kAxis);
  EXPECT_TRUE(row_band_has(im, 8, 24, ink::kLabel));
  EXPECT_NE(im.at(1, 1), ink::kPaper);  // the strip's own off-white page, not the charts'
}

}  // namespace
}  // namespace satsim::render
