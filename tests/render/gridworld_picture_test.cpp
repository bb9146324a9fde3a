#include "render/gridworld_picture.h"

#include <gtest/gtest.h>

#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

struct CellPixels {
  int cx;
  int cy;
  int x0;
  int y0;
};

CellPixels cell_pixels(const GridLayout& l, int x, int y) {
  const int x0 = l.grid_x_px + x * l.cell_px, y0 = l.grid_y_px + y * l.cell_px;
  return {x0 + l.cell_px / 2, y0 + l.cell_px / 2, x0, y0};
}

TEST(GridPicture, LayoutPlacesCellsAfterMarginAndTitle) {
  const GridPicture g = test::sample_grid(false, false);
  const GridLayout l = grid_layout(g, GridPictureOptions{});
  EXPECT_EQ(l.grid_x_px, 16);
  EXPECT_EQ(l.grid_y_px, 44);
  EXPECT_EQ(l.width_px, 2 * 16 + 4 * 40);
  EXPECT_EQ(l.height_px, 44 + 3 * 40 + 16);
}

TEST(GridPicture, ArrowsPointOnlyTheChosenWays) {
  const GridPicture g = test::sample_grid(false, false);
  Renderer r(16, 16);
  const Image im = render_gridworld(r, g, GridPictureOptions{});
  const GridLayout l = grid_layout(g, GridPictureOptions{});
  // Lower-right cell (3, 2): only North, as in the paper's worked case.
  const CellPixels c = cell_pixels(l, 3, 2);
  EXPECT_EQ(im.at(c.cx, c.cy - 6), kGridArrow);   // shaft
  EXPECT_EQ(im.at(c.cx, c.cy - 13), kGridArrow);  // head
  EXPECT_EQ(im.at(c.cx, c.cy + 8), kGridOpen);
  EXPECT_EQ(im.at(c.cx + 8, c.cy), kGridOpen);
  EXPECT_EQ(im.at(c.cx - 8, c.cy), kGridOpen);
  // Start cell (0, 2): North and East, drawn over the start colour.
  const CellPixels s = cell_pixels(l, 0, 2);
  EXPECT_EQ(im.at(s.cx, s.cy - 8), kGridArrow);
  EXPECT_EQ(im.at(s.cx + 8, s.cy), kGridArrow);
  EXPECT_EQ(im.at(s.cx - 8, s.cy), kGridStart);
  EXPECT_EQ(im.at(s.cx, s.cy + 8), kGridStart);
  // World kinds.
  EXPECT_EQ(im.at(cell_pixels(l, 1, 1).cx, cell_pixels(l, 1, 1).cy), kGridObstacle);
  EXPECT_EQ(im.at(cell_pixels(l, 3, 0).x0 + 30, cell_pixels(l, 3, 0).y0 + 30), kGridGoal);
  EXPECT_EQ(im.at(cell_pixels(l, 3, 1).x0 + 30, cell_pixels(l, 3, 1).y0 + 30), kGridHazard);
}

TEST(GridPicture, HeatWedgesFollowTheirActionsValues) {
  GridPicture g = test::sample_grid(true, false);
  g.action_mask.clear();
  // Cell (2, 0): N and E equal, S lowest, W highest.
  const std::size_t i = 2;
  g.heat[4 * i + 0] = 0.5;
  g.heat[4 * i + 1] = 0.0;
  g.heat[4 * i + 2] = 0.5;
  g.heat[4 * i + 3] = 1.0;
  Renderer r(16, 16);
  const Image im = render_gridworld(r, g, GridPictureOptions{});
  const CellPixels c = cell_pixels(grid_layout(g, GridPictureOptions{}), 2, 0);
  const Rgba8 north = im.at(c.cx, c.y0 + 5), south = im.at(c.cx, c.y0 + 35);
  const Rgba8 east = im.at(c.x0 + 35, c.cy), west = im.at(c.x0 + 5, c.cy);
  EXPECT_EQ(north, east);
  EXPECT_NE(north, south);
  EXPECT_NE(north, west);
  EXPECT_EQ(south, (Rgba8{255, 255, 229, 255}));  // lowest value: light end of the ramp
  EXPECT_EQ(west, (Rgba8{140, 45, 4, 255}));      // highest value: dark end
  EXPECT_GT(grid_layout(g, GridPictureOptions{}).width_px, 2 * 16 + 4 * 40);  // room for the colour bar
}

TEST(GridPicture, TrajectoryIsDrawnBetweenCellCentres) {
  const GridPicture g = test::sample_grid(false, true);
  Renderer r(16, 16);
  const Image im = render_gridworld(r, g, GridPictureOptions{});
  const GridLayout l = grid_layout(g, GridPictureOptions{});
  const CellPixels a = cell_pixels(l, 0, 1);
  EXPECT_EQ(im.at(a.cx, a.y0), kGridTrajectory);           // between (0, 1) and (0, 0)
  EXPECT_EQ(im.at(cell_pixels(l, 2, 0).x0, cell_pixels(l, 2, 0).cy), kGridTrajectory);  // between (1, 0) and (2, 0)
  EXPECT_NE(im.at(cell_pixels(l, 2, 2).x0 + 5, cell_pixels(l, 2, 2).cy), kGridTrajectory);
}

TEST(GridPicture, CollisionIsARedBarOnTheEdgeHit) {
  const GridPicture g = test::sample_grid(false, true);  // bumps north at (0, 0)
  Renderer r(16, 16);
  const Image im = render_gridworld(r, g, GridPictureOptions{});
  const CellPixels c = cell_pixels(grid_layout(g, GridPictureOptions{}), 0, 0);
  EXPECT_EQ(im.at(c.x0 + 6, c.y0 + 2), kGridCollision);   // along the northern edge
  EXPECT_NE(im.at(c.x0 + 6, c.y0 + 36), kGridCollision);  // not the southern one
  EXPECT_NE(im.at(c.x0 + 2, c.y0 + 20), kGridCollision);  // nor the western one
}

TEST(GridPicture, ValuesOfBothSignsUseAScaleCentredAtZero) {
  GridPicture g = test::sample_grid(true, false);
  g.action_mask.clear();
  for (double& v : g.heat) v = 0.5;
  const std::size_t i = 2;   // cell (2, 0): N = -1 (the lowest), S = 0, E = 0.5, W = 1
  g.heat[4 * i + 0] = -1.0;
  g.heat[4 * i + 1] = 0.0;
  g.heat[4 * i + 3] = 1.0;
  Renderer r(16, 16);
  const Image im = render_gridworld(r, g, GridPictureOptions{});
  const CellPixels c = cell_pixels(grid_layout(g, GridPictureOptions{}), 2, 0);
  const Rgba8 north = im.at(c.cx, c.y0 + 5), south = im.at(c.cx, c.y0 + 35), west = im.at(c.x0 + 5, c.cy);
  EXPECT_EQ(south, (Rgba8{247, 247, 247, 255}));  // zero: the neutral middle, whatever the range
  EXPECT_GT(north.b, north.r);                    // below zero: blue
  EXPECT_GT(west.r, west.b);                      // above zero: red
}

TEST(GridPicture, RejectsInconsistentInput) {
  GridPicture g = test::sample_grid(false, false);
  g.cells.pop_back();
  try {
    check_grid_picture(g);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GridPicture.cells"), std::string::npos);
  }
  g = test::sample_grid(false, false);
  g.trajectory = {{4, 0}};
  EXPECT_THROW(check_grid_picture(g), std::invalid_argument);
  g = test::sample_grid(true, false);
  g.heat.resize(47);
  EXPECT_THROW(check_grid_picture(g), std::invalid_argument);
  g = test::sample_grid(false, true);
  g.collisions = {{0, 0, 4}};  // not an action
  EXPECT_THROW(check_grid_picture(g), std::invalid_argument);
}

TEST(GridPicture, MatchesGolden) {
  Renderer r(16, 16);
  const Image im = render_gridworld(r, test::sample_grid(true, true), GridPictureOptions{});
  const test::GoldenResult g = test::compare_golden(im, "grid_heat_trajectory.png");
  EXPECT_TRUE(g.ok) << g.message;
}

}  // namespace
}  // namespace satsim::render
