// runner/stats/wilson_interval.h against intervals worked out by hand (z = 1.96).
#include "runner/stats/wilson_interval.h"

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

TEST(WilsonInterval, TenOfTenIsNotZeroWidth) {
  // z^2/n = 0.38415; centre (1 + 0.19207) / 1.38415 = 0.86122; half 1.96 sqrt(0.38415/40) / 1.38415 = 0.13877.
  const auto [lo, hi] = wilson_interval_95(1.0, 10);
  EXPECT_NEAR(lo, 0.7225, 5e-5);
  EXPECT_NEAR(hi, 1.0, 1e-12);  // centre + half is 1 exactly on paper
}

TEST(WilsonInterval, HalfOfAHundredIsSymmetric) {
  // centre 0.5; half 1.96 sqrt(0.0025 + 0.38415/40000) / 1.038415 = 0.09617.
  const auto [lo, hi] = wilson_interval_95(0.5, 100);
  EXPECT_NEAR(lo, 0.4038, 5e-5);
  EXPECT_NEAR(hi, 0.5962, 5e-5);
}

TEST(WilsonInterval, NoTrialsIsTheWholeRange) {
  EXPECT_EQ(wilson_interval_95(0.3, 0), (std::pair{0.0, 1.0}));
  const auto [lo, hi] = wilson_interval_95(0.0, 10);  // the mirror of ten of ten
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 1 - 0.7225, 5e-5);
}

}  // namespace
}  // namespace satsim::runner
