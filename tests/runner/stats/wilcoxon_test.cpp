#include "runner/stats/wilcoxon.h"

#include <gtest/gtest.h>

#include <vector>

namespace satsim::runner {
namespace {

// d = +1 +2 +3 -4 +5: ranks 1..5, W+ = 11, W- = 4. Sign assignments of {1..5} with a
// rank sum <= 4: {}, {1}, {2}, {3}, {4}, {1,2}, {1,3} -> 7 of 32; p = 2 * 7 / 32.
TEST(Wilcoxon, ExactWithoutTies) {
  const std::vector<double> x = {1, 2, 3, 0, 5}, y = {0, 0, 0, 4, 0};
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.n, 5u);
  EXPECT_EQ(r.w_plus, 11.0);
  EXPECT_EQ(r.w_minus, 4.0);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_two_sided, 14.0 / 32.0);
}

// d = 0 +1 -1 +2 +2 +3: the zero is dropped; |d| = 1 1 2 2 3 get mid-ranks 1.5 1.5 3.5 3.5 5,
// W+ = 13.5, W- = 1.5. Doubled ranks 3 3 7 7 10 (total 30); W2+ >= 27 iff the negative
// set sums to <= 3: {}, {3}, {3'} -> 3 of 32; p = 6 / 32.
TEST(Wilcoxon, ExactWithTiesAndAZero) {
  const std::vector<double> d = {0, 1, -1, 2, 2, 3};
  const std::vector<double> zero(d.size(), 0.0);
  const WilcoxonResult r = wilcoxon_signed_rank(d, zero);
  EXPECT_EQ(r.n, 5u);
  EXPECT_EQ(r.w_plus, 13.5);
  EXPECT_EQ(r.w_minus, 1.5);
  EXPECT_DOUBLE_EQ(r.p_two_sided, 6.0 / 32.0);
}

TEST(Wilcoxon, SymmetricInItsArguments) {
  const std::vector<double> x = {0.1, 0.4, 0.35, 0.2, 0.05, 0.3}, y = {0.05, 0.2, 0.4, 0.1, 0.0, 0.1};
  const WilcoxonResult a = wilcoxon_signed_rank(x, y), b = wilcoxon_signed_rank(y, x);
  EXPECT_EQ(a.w_plus, b.w_minus);
  EXPECT_DOUBLE_EQ(a.p_two_sided, b.p_two_sided);
}

// n = 30, every difference positive: W+ = 465, mean 232.5, variance 30*31*61/24 = 2363.75;
// z = (232.5 - 0.5) / sqrt(2363.75) = 4.7719, p = erfc(z / sqrt 2) = 1.8254e-6.
TEST(Wilcoxon, NormalApproximationAboveTwentyFive) {
  std::vector<double> x(30), y(30, 0.0);
  for (int i = 0; i < 30; ++i) x[static_cast<std::size_t>(i)] = i + 1;
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.w_plus, 465.0);
  EXPECT_NEAR(r.p_two_sided, 1.825371456e-6, 1e-12);
}

TEST(Wilcoxon, NoDifferencesGiveOne) {
  const std::vector<double> x = {1, 2, 3};
  const WilcoxonResult r = wilcoxon_signed_rank(x, x);
  EXPECT_EQ(r.n, 0u);
  EXPECT_EQ(r.p_two_sided, 1.0);
  EXPECT_THROW(wilcoxon_signed_rank(x, std::vector<double>{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::runner
