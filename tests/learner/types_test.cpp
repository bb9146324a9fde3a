#include "learner/types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// row_max is the value std::max_element finds, the leftmost of equal entries, on the 4-entry
// rows it reduces pairwise and on others; the sign of a zero tells which entry was taken.
TEST(RowMax, TheLargestValueAndTheLeftmostOfEqualEntries) {
  const std::vector<double> four{0.5, -1.0, 2.0, 1.5}, five{0.5, -1.0, 2.0, 1.5, 3.0};
  EXPECT_EQ(row_max(four), 2.0);
  EXPECT_EQ(row_max(five), 3.0);
  EXPECT_EQ(row_max(std::vector<double>{-3.0}), -3.0);
  const std::vector<double> minus_first{-0.0, 0.0, -1.0, -2.0}, plus_first{0.0, -0.0, -1.0, -2.0};
  const std::vector<double> right_half{-1.0, -2.0, -0.0, 0.0};  // the max sits in the right pair
  EXPECT_TRUE(std::signbit(row_max(minus_first)));
  EXPECT_FALSE(std::signbit(row_max(plus_first)));
  EXPECT_TRUE(std::signbit(row_max(right_half)));
  EXPECT_TRUE(std::signbit(row_max(std::vector<double>{-1.0, -0.0, -2.0, 0.0, 0.0})));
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
