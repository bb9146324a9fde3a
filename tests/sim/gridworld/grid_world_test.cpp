#include "sim/gridworld/grid_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace satsim::grid {
namespace {

const std::string kMaps = std::string(SATSIM_SOURCE_DIR) + "/scenarios/maps/";

// y=2: . . # G
// y=1: . H . .
// y=0: S . . .
GridMap small_map() { return parse_map("..#G\n.H..\nS...\n", "small"); }

TEST(GridWorld, AMoveIntoOpenGround) {
  const GridWorld w(small_map(), 1.0);
  Rng rng(1);
  const GridStep s = w.step(w.map().index(0, 0), East, rng);
  EXPECT_EQ(s.next, w.map().index(1, 0));
  EXPECT_EQ(s.reward, 0.0);
  EXPECT_FALSE(s.terminal);
  EXPECT_FALSE(s.collided);
  EXPECT_FALSE(s.hazard);
}

TEST(GridWorld, AWallBumpCostsOneAndStays) {
  const GridWorld w(small_map(), 1.0);
  Rng rng(1);
  const std::uint32_t below_wall = w.map().index(2, 1);
  const GridStep s = w.step(below_wall, North, rng);
  EXPECT_EQ(s.next, below_wall);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_TRUE(s.collided);
  EXPECT_FALSE(s.terminal);
  EXPECT_FALSE(s.hazard);
}

TEST(GridWorld, TheBorderIsAWallToo) {
  const GridWorld w(small_map(), 1.0);
  Rng rng(1);
  for (std::uint32_t a : {South, West}) {
    const GridStep s = w.step(w.start_state(), a, rng);
    EXPECT_EQ(s.next, w.start_state());
    EXPECT_EQ(s.reward, -1.0);
    EXPECT_TRUE(s.collided);
  }
  const std::uint32_t ne_of_goal_row = w.map().index(3, 1);
  EXPECT_TRUE(w.step(ne_of_goal_row, East, rng).collided);
  EXPECT_TRUE(w.step(w.map().index(0, 2), North, rng).collided);
}

TEST(GridWorld, TheGoalPaysOneAndEndsTheEpoch) {
  const GridWorld w(small_map(), 1.0);
  Rng rng(1);
  const GridStep s = w.step(w.map().index(3, 1), North, rng);
  EXPECT_EQ(s.next, w.goal_state());
  EXPECT_EQ(s.reward, 1.0);
  EXPECT_TRUE(s.terminal);
  EXPECT_FALSE(s.collided);
}

TEST(GridWorld, AHazardPenalisesAndSendsTheAgentToTheStart) {
  const GridWorld w(small_map(), 1.0, {.goal = 1.0, .collision = -1.0, .step = 0.0, .hazard = -5.0});
  Rng rng(1);
  for (const auto& [x, y, a] : {std::tuple{1, 0, North}, std::tuple{0, 1, East}, std::tuple{2, 1, West}}) {
    const GridStep s = w.step(w.map().index(x, y), a, rng);
    EXPECT_EQ(s.next, w.start_state());
    EXPECT_EQ(s.reward, -5.0);
    EXPECT_TRUE(s.hazard);
    EXPECT_FALSE(s.terminal);
    EXPECT_FALSE(s.collided);
  }
}

TEST(GridWorld, TheStepRewardIsAddedToEveryStep) {
  const GridWorld w(small_map(), 1.0, {.goal = 1.0, .collision = -1.0, .step = -0.25, .hazard = -1.0});
  Rng rng(1);
  EXPECT_EQ(w.step(w.start_state(), East, rng).reward, -0.25);
  EXPECT_EQ(w.step(w.start_state(), West, rng).reward, -1.25);
  EXPECT_EQ(w.step(w.map().index(3, 1), North, rng).reward, 0.75);
  EXPECT_EQ(w.step(w.map().index(1, 0), North, rng).reward, -1.25);
}

TEST(GridWorld, Figure1LowerRightCellHasOnlyUp) {
  // Section 3.5: in the lower-right cell only Up satisfies. Here every other action collides.
  const GridWorld w(load_map(kMaps + "figure1.txt"), 1.0);
  Rng rng(1);
  const std::uint32_t corner = w.map().index(5, 0);  // the paper's (6,1)
  const GridStep up = w.step(corner, North, rng);
  EXPECT_TRUE(up.terminal);
  EXPECT_EQ(up.reward, 1.0);
  for (std::uint32_t a : {South, East, West}) {
    const GridStep s = w.step(corner, a, rng);
    EXPECT_TRUE(s.collided) << a;
    EXPECT_EQ(s.next, corner);
  }
  // Three from the right, two from the bottom: Up is the wall, East heads for the goal.
  const std::uint32_t squeeze = w.map().index(3, 1);
  EXPECT_TRUE(w.step(squeeze, North, rng).collided);
  EXPECT_EQ(w.step(squeeze, East, rng).next, w.map().index(4, 1));
  EXPECT_TRUE(w.step(w.map().index(4, 1), East, rng).terminal);
}

TEST(GridWorld, SlipFrequenciesMatchRcByChiSquare) {
  // rc = 0.6: the intended direction 60 %, each other 13.3 % (Section 4.1).
  const GridWorld w(small_map(), 0.6);
  Rng rng(20240601);
  constexpr int kDraws = 120000;
  for (std::uint32_t a = 0; a < kNumActions; ++a) {
    int counts[kNumActions] = {};
    for (int i = 0; i < kDraws; ++i) ++counts[w.actual_direction(a, rng)];
    double chi2 = 0.0;
    for (std::uint32_t d = 0; d < kNumActions; ++d) {
      const double expected = kDraws * (d == a ? 0.6 : 0.4 / 3.0);
      chi2 += (counts[d] - expected) * (counts[d] - expected) / expected;
    }
    // 3 degrees of freedom: P(chi2 > 11.34) = 0.01 for a correct sampler.
    EXPECT_LT(chi2, 11.34) << "action " << a << ": " << counts[0] << " " << counts[1] << " " << counts[2] << " "
                           << counts[3];
    EXPECT_NEAR(counts[a] / double(kDraws), 0.6, 0.005);
  }
}

TEST(GridWorld, StepUsesTheSlipDraw) {
  // From the open middle cell (1,1) of a 3x3 world, East at rc = 0.6 lands East 60 % of
  // the time and North, South or West 13.3 % each.
  const GridWorld w(parse_map("..G\n...\nS..\n", "open3"), 0.6);
  Rng rng(99);
  const GridMap& m = w.map();
  constexpr int kDraws = 60000;
  int east = 0, north = 0, south = 0, west = 0;
  for (int i = 0; i < kDraws; ++i) {
    const std::uint32_t n = w.step(m.index(1, 1), East, rng).next;
    east += n == m.index(2, 1);
    north += n == m.index(1, 2);
    south += n == m.index(1, 0);
    west += n == m.index(0, 1);
  }
  EXPECT_EQ(east + north + south + west, kDraws);
  EXPECT_NEAR(east / double(kDraws), 0.6, 0.01);
  for (int c : {north, south, west}) EXPECT_NEAR(c / double(kDraws), 0.4 / 3.0, 0.01);
}

TEST(GridWorld, OneRandomDrawPerStep) {
  const GridWorld w(small_map(), 0.6);
  Rng rng(5), reference(5);
  for (int i = 0; i < 1000; ++i) {
    (void)w.step(w.map().index(1 + i % 2, 0), static_cast<std::uint32_t>(i % 4), rng);
    (void)reference.next_u64();
    ASSERT_EQ(rng, reference) << i;
  }
}

TEST(GridWorld, RcOneNeverSlips) {
  const GridWorld w(small_map(), 1.0);
  Rng rng(3);
  for (int i = 0; i < 20000; ++i) {
    const auto a = static_cast<std::uint32_t>(i % 4);
    ASSERT_EQ(w.actual_direction(a, rng), a);
  }
}

TEST(GridWorld, Accessors) {
  const GridWorld w(small_map(), 0.9);
  EXPECT_EQ(w.num_states(), 12u);
  EXPECT_EQ(w.start_state(), 0u);
  EXPECT_EQ(w.goal_state(), 11u);
  EXPECT_EQ(w.rc(), 0.9);
  EXPECT_EQ(w.rewards().collision, -1.0);
  const std::vector<std::uint32_t> open(w.open_cells().begin(), w.open_cells().end());
  EXPECT_EQ(open, w.map().open_cells());
  EXPECT_EQ(open.size(), 9u);  // 12 cells less the wall, the hazard and the goal
}

TEST(GridWorld, RejectsBadParameters) {
  for (double rc : {0.0, -0.5, 1.0000001, std::nan("")}) EXPECT_THROW(GridWorld(small_map(), rc), std::invalid_argument);
  EXPECT_THROW(GridWorld(small_map(), 0.9, {.goal = std::numeric_limits<double>::infinity()}), std::invalid_argument);
  GridMap broken = small_map();
  broken.cells.pop_back();
  EXPECT_THROW(GridWorld(broken, 0.9), std::invalid_argument);
  GridMap wrong_start = small_map();
  wrong_start.start = 1;
  EXPECT_THROW(GridWorld(wrong_start, 0.9), std::invalid_argument);
  try {
    GridWorld(small_map(), 0.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "GridWorld: rc must be in (0, 1], got 0");
  }
}

}  // namespace
}  // namespace satsim::grid
