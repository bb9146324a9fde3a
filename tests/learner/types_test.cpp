#include "learner/types.h"

#include <gtest/gtest.h>

#include <cmath>

namespace satsim::learner {
namespace {

TEST(ActionMask, MembersAndSizes) {
  EXPECT_EQ(all_actions(4), 0b1111u);
  EXPECT_EQ(all_actions(kMaxActions), 0xFFu);
  EXPECT_EQ(set_size(0b1011u), 3u);
  EXPECT_TRUE(contains(0b1010u, 1));
  EXPECT_FALSE(contains(0b1010u, 2));
  // Members of 0b1011 in order: 0, 1, 3.
  EXPECT_EQ(nth_member(0b1011u, 0), 0u);
  EXPECT_EQ(nth_member(0b1011u, 1), 1u);
  EXPECT_EQ(nth_member(0b1011u, 2), 3u);
}

TEST(FlushTiny, ZeroesOnlyValuesBelowTheThreshold) {
  EXPECT_EQ(flush_tiny(1e-251), 0.0);
  EXPECT_EQ(flush_tiny(-1e-251), 0.0);
  EXPECT_EQ(flush_tiny(4.9e-324), 0.0);  // the smallest subnormal
  EXPECT_EQ(flush_tiny(1e-249), 1e-249);
  EXPECT_EQ(flush_tiny(-0.5), -0.5);
}

}  // namespace
}  // namespace satsim::learner
