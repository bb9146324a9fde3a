// One test trial (runner/gridworld/test_trial.h) on a 4 x 3 map without slip, counted by
// hand: the shortest path, a policy that bumps until the cap, and what the hooks see.

#include <gtest/gtest.h>

#include <vector>

#include "runner/gridworld/test_trial.h"
#include "sim/gridworld/grid_map.h"

namespace satsim::runner {
namespace {

// y=2: . . # G
// y=1: . H . .
// y=0: S . . .
grid::GridWorld world() { return grid::GridWorld(grid::parse_map("..#G\n.H..\nS...\n", "small"), 1.0); }

TEST(TestTrial, EastThenNorthReachesTheGoalInFiveSteps) {
  const grid::GridWorld w = world();
  const grid::GridMap& map = w.map();
  Rng rng(3);
  std::vector<std::uint32_t> before, after;
  const TestTrial t = run_test_trial(
      w, 100, rng,
      [&](std::uint32_t s, Rng&) { return map.x_of(s) < 3 ? grid::East : grid::North; },
      [&](std::uint32_t s, auto, const Rng&) { before.push_back(s); },
      [&](std::uint32_t, const grid::GridStep& r) { after.push_back(r.next); });
  EXPECT_EQ(t.steps, 5);  // (0,0) -> (3,0) east, then (3,1), (3,2) north
  EXPECT_EQ(t.collisions, 0);
  EXPECT_TRUE(t.reached);
  EXPECT_EQ(before.front(), w.start_state());
  EXPECT_EQ(after.back(), map.index(3, 2));
  ASSERT_EQ(before.size(), 5u);
  for (std::size_t i = 1; i < before.size(); ++i) EXPECT_EQ(before[i], after[i - 1]);
}

TEST(TestTrial, BumpingIntoTheBorderStopsAtTheCap) {
  const grid::GridWorld w = world();
  Rng rng(3);
  int hooks = 0;
  const TestTrial t = run_test_trial(
      w, 7, rng, [](std::uint32_t, Rng&) { return grid::West; }, [](std::uint32_t, auto, const Rng&) {},
      [&](std::uint32_t s, const grid::GridStep& r) { hooks += r.next == s ? 1 : 0; });
  EXPECT_EQ(t.steps, 7);
  EXPECT_EQ(t.collisions, 7);  // every step a bump: the agent stays on the start cell
  EXPECT_EQ(hooks, 7);
  EXPECT_FALSE(t.reached);
}

}  // namespace
}  // namespace satsim::runner
