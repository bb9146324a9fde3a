#include "render/policy_map.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

TEST(PolicyMap, EachBinIsFilledWithItsActionsColour) {
  const PolicyMap m = test::sample_policy_map();
  Renderer r(16, 16);
  const Image im = render_policy_map(r, m);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const PolicyCell c = policy_cell(m, row, col);
      // Near a corner: clear of the letter and the cross.
      EXPECT_EQ(im.at(c.x + 4, c.y + c.size / 2), policy_action_color((row + col) % 3)) << row << "," << col;
    }
  }
  // Row 0 is the bottom row: bin (0, 0) sits below bin (1, 0).
  EXPECT_GT(policy_cell(m, 0, 0).y, policy_cell(m, 1, 0).y);
  // Bin (0, 0) was never visited: its centre diagonal is crossed, a visited bin's is not.
  const PolicyCell unvisited = policy_cell(m, 0, 0), visited = policy_cell(m, 0, 1);
  EXPECT_NE(im.at(unvisited.x + 12, unvisited.y + 12), policy_action_color(0));
  EXPECT_EQ(im.at(visited.x + 12, visited.y + 12), policy_action_color(1));
}

TEST(PolicyMap, MatchesGolden) {
  Renderer r(16, 16);
  const test::GoldenResult g = test::compare_golden(render_policy_map(r, test::sample_policy_map()), "policy_map.png");
  EXPECT_TRUE(g.ok) << g.message;
}

TEST(PolicyMap, RejectsMismatchedSizes) {
  PolicyMap m = test::sample_policy_map();
  m.action.pop_back();
  EXPECT_THROW(check_policy_map(m), std::invalid_argument);
  m = test::sample_policy_map();
  m.action[0] = 3;  // only three actions are named
  EXPECT_THROW(check_policy_map(m), std::invalid_argument);
  m = test::sample_policy_map();
  m.mu_r.pop_back();
  EXPECT_THROW(check_policy_map(m), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::render
