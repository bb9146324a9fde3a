#include "sim/gridworld/optimal_policy.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/gridworld/grid_map.h"

namespace satsim::grid {
namespace {

const std::string kMaps = std::string(SATSIM_SOURCE_DIR) + "/scenarios/maps/";

TEST(OptimalPolicy, StepsToGoalInAOneRowCorridorByHand) {
  // S M G in one row: East is best everywhere. A step goes East with probability rc and
  // each other direction with (1 - rc) / 3: North and South hit a wall and stay, West stays
  // at S but slips M back to S. So E_S = 1 + rc E_M + (1 - rc) E_S and
  // E_M = 1 + (1 - rc) / 3 E_S + 2 (1 - rc) / 3 E_M: at rc = 1, E_S = 2; at rc = 0.6,
  // E_S = 5/3 + E_M and E_M = 55/27, so E_S = 100/27 = 3.7037 (the cap of 3000 sweeps
  // leaves a vanishing tail).
  const GridMap row = parse_map("S.G\n", "row");
  EXPECT_NEAR(optimal_policy_steps_to_goal(row, 1.0, 0.9, 3000), 2.0, 1e-12);
  EXPECT_NEAR(optimal_policy_steps_to_goal(row, 0.6, 0.9, 3000), 100.0 / 27.0, 1e-9);
  // With a cap of one sweep the answer is E[min(steps, 1)] = 1: a lower bound.
  EXPECT_NEAR(optimal_policy_steps_to_goal(row, 0.6, 0.9, 1), 1.0, 1e-12);
}

TEST(OptimalPolicy, Corridors16TrapsARewardMaximiserInASafeZoneAtLowRc) {
  // Section 4.1: with much slip, the collisions in a narrow corridor outweigh the goal,
  // and the best a reward maximiser can do is to stay away from the walls.
  const GridMap corridors = load_map(kMaps + "corridors16.txt");
  EXPECT_GT(optimal_policy_steps_to_goal(corridors, 0.6, 0.9, 3000), 2000.0);
  EXPECT_GT(optimal_policy_steps_to_goal(corridors, 0.6, 0.995, 3000), 2000.0);
  // With little slip it crosses: 30 moves, plus a few lost to slips.
  const double crossing = optimal_policy_steps_to_goal(corridors, 0.99, 0.95, 3000);
  EXPECT_GT(crossing, 30.0);
  EXPECT_LT(crossing, 31.0);
  // Without the wall the same slip does not keep it from the goal.
  std::string open_text = std::string(15, '.') + "G\n";  // 16x16, no obstacles
  for (int row = 0; row < 14; ++row) open_text += std::string(16, '.') + "\n";
  open_text += "S" + std::string(15, '.') + "\n";
  const GridMap open = parse_map(open_text, "open16");
  EXPECT_LT(optimal_policy_steps_to_goal(open, 0.6, 0.9, 3000), 100.0);
}

}  // namespace
}  // namespace satsim::grid
