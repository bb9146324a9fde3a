#include "sim/gridworld/optimal_policy.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/gridworld/grid_map.h"

namespace satsim::grid {
namespace {

const std::string kMaps = std::string(SATSIM_SOURCE_DIR) + "/scenarios/maps/";

TEST(OptimalPolicy, AOneRowCorridorByHand) {
  // S M G in one row: East is best everywhere, for reward and for collisions alike. A step
  // goes East with probability rc and each other direction with (1 - rc) / 3: North and
  // South hit the border and stay, West stays at S but slips M back to S. So
  // T_S = 1 + rc T_M + (1 - rc) T_S, T_M = 1 + (1 - rc) / 3 T_S + 2 (1 - rc) / 3 T_M, and the
  // collisions C_S = (1 - rc) + rc C_M + (1 - rc) C_S, C_M = 2 (1 - rc) / 3 + (1 - rc) / 3 C_S
  // + 2 (1 - rc) / 3 C_M. At rc = 1: 2 steps, no collision; at rc = 0.6: T_S = 100/27 and
  // C_S = 34/27; at rc = 0.7: 150/49 and 38/49.
  const GridMap row = parse_map("S.G\n", "row");
  for (const auto& o : {optimal_policy_outcome(GridWorld(row, 1.0), 0.9), fewest_collision_outcome(GridWorld(row, 1.0))}) {
    ASSERT_TRUE(o.has_value());
    EXPECT_NEAR(o->steps, 2.0, 1e-12);
    EXPECT_NEAR(o->collisions, 0.0, 1e-12);
  }
  for (const auto& o : {optimal_policy_outcome(GridWorld(row, 0.6), 0.9), fewest_collision_outcome(GridWorld(row, 0.6))}) {
    ASSERT_TRUE(o.has_value());
    EXPECT_NEAR(o->steps, 100.0 / 27.0, 1e-9);
    EXPECT_NEAR(o->collisions, 34.0 / 27.0, 1e-9);
  }
  const auto o = optimal_policy_outcome(GridWorld(row, 0.7), 0.9);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR(o->steps, 150.0 / 49.0, 1e-9);
  EXPECT_NEAR(o->collisions, 38.0 / 49.0, 1e-9);
}

TEST(OptimalPolicy, Corridors16TrapsARewardMaximiserInASafeZoneAtLowRc) {
  // Section 4.1: with much slip, the collisions in a narrow corridor outweigh the goal,
  // and the best a reward maximiser can do is to stay away from the walls until slips carry
  // it through; a policy that minds only collisions still crosses.
  const GridMap corridors = load_map(kMaps + "corridors16.txt");
  EXPECT_GT(optimal_policy_outcome(GridWorld(corridors, 0.6), 0.9).value().steps, 2000.0);
  EXPECT_GT(optimal_policy_outcome(GridWorld(corridors, 0.6), 0.995).value().steps, 2000.0);
  EXPECT_LT(fewest_collision_outcome(GridWorld(corridors, 0.6)).value().steps, 100.0);
  // With little slip it crosses: 30 moves, plus a few lost to slips.
  const double crossing = optimal_policy_outcome(GridWorld(corridors, 0.99), 0.95).value().steps;
  EXPECT_GT(crossing, 30.0);
  EXPECT_LT(crossing, 31.0);
  // Without the wall the same slip does not keep it from the goal.
  std::string open_text = std::string(15, '.') + "G\n";  // 16x16, no obstacles
  for (int row = 0; row < 14; ++row) open_text += std::string(16, '.') + "\n";
  open_text += "S" + std::string(15, '.') + "\n";
  const GridMap open = parse_map(open_text, "open16");
  EXPECT_LT(optimal_policy_outcome(GridWorld(open, 0.6), 0.9).value().steps, 100.0);
}

TEST(OptimalPolicy, TheFewestCollisionPolicyTradesStepsForCollisions) {
  // corridors16 at rc 0.9, gamma 0.95. The figures are those of tools/reference_policies.py,
  // an independent implementation in numpy (its value iteration and linear solve):
  // optimal 34.9 steps and 0.4305 collisions, fewest-collision 35.5 and 0.3948.
  const GridWorld world(load_map(kMaps + "corridors16.txt"), 0.9);
  const PolicyOutcome optimal = optimal_policy_outcome(world, 0.95).value();
  const PolicyOutcome fewest = fewest_collision_outcome(world).value();
  EXPECT_NEAR(optimal.steps, 34.9, 0.05);
  EXPECT_NEAR(optimal.collisions, 0.4305, 5e-5);
  EXPECT_NEAR(fewest.steps, 35.5, 0.05);
  EXPECT_NEAR(fewest.collisions, 0.3948, 5e-5);
  EXPECT_LT(fewest.collisions, optimal.collisions);
}

TEST(OptimalPolicy, ValuesThatDoNotSettleAreNotSolved) {
  // "S.G" at rc 0.99 with a reward of +1 a step and nothing for the goal or a bump: the best
  // policy puts the goal off, pushing West everywhere (at S North, South and West tie). Then
  // p = (1 - rc) / 3 = 1/300: S moves to M with p; M goes back to S with rc, stays with 2p
  // (North and South bump) and ends with p. So T_S = 1/p + T_M and p T_M = 1 + rc / p,
  // T_M = 89 400, T_S = 89 700; the bumps, rc + 2p at S and 2p at M, give C_S = 299 + C_M and
  // p C_M = 2p + 299 rc, C_M = 88 805, C_S = 89 104. Value iteration contracts by gamma
  // times the largest eigenvalue of that chain, 0.999985: at gamma 0.9 it settles, at
  // 0.99999 a sweep still changes the values by about 0.08 (0.999975^100000) at the last.
  const GridRewards stay_out{.goal = 0.0, .collision = 0.0, .step = 1.0, .hazard = 0.0};
  const GridWorld world(parse_map("S.G\n", "row"), 0.99, stay_out);
  const auto settled = optimal_policy_outcome(world, 0.9);
  ASSERT_TRUE(settled.has_value());
  EXPECT_NEAR(settled->steps, 89700.0, 1e-3);  // the system I - P_pi has a condition number near 10^5
  EXPECT_NEAR(settled->collisions, 89104.0, 1e-3);
  EXPECT_FALSE(optimal_policy_outcome(world, 0.99999).has_value());
}

TEST(OptimalPolicy, AWorldTooLargeIsNotSolved) {
  // 65 x 64 = 4160 cells, more than kMaxSolvedCells (4096); 64 x 64 is solved.
  const auto open_map = [](int width, int height) {
    std::string text = std::string(static_cast<std::size_t>(width - 1), '.') + "G\n";
    for (int row = 0; row < height - 2; ++row) text += std::string(static_cast<std::size_t>(width), '.') + "\n";
    return parse_map(text + "S" + std::string(static_cast<std::size_t>(width - 1), '.') + "\n", "open");
  };
  const GridWorld large(open_map(65, 64), 0.9), fits(open_map(64, 64), 0.9);
  EXPECT_FALSE(optimal_policy_outcome(large, 0.95).has_value());
  EXPECT_FALSE(fewest_collision_outcome(large).has_value());
  const auto solved = optimal_policy_outcome(fits, 0.95);
  ASSERT_TRUE(solved.has_value());
  EXPECT_GT(solved->steps, 126.0);  // 63 + 63 moves at least
}

}  // namespace
}  // namespace satsim::grid
