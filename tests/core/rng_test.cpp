#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace satsim {
namespace {

// Reference values of xoshiro256** from the authors' C code with state {1, 2, 3, 4}:
// the first outputs are 11520, 0, 1509978240, 1215971899390074240.
TEST(Rng, MatchesReferenceXoshiro256StarStar) {
  Rng rng;
  rng.set_state({1, 2, 3, 4});
  EXPECT_EQ(rng.next_u64(), 11520u);
  EXPECT_EQ(rng.next_u64(), 0u);
  EXPECT_EQ(rng.next_u64(), 1509978240u);
  EXPECT_EQ(rng.next_u64(), 1215971899390074240u);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Rng, Uniform01StaysInHalfOpenUnitInterval) {
  Rng rng(7);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean of n uniforms has sd 1/sqrt(12 n) ~ 6.5e-4; 5 sd is a loose, seeded bound.
  EXPECT_NEAR(sum / n, 0.5, 5 * 6.5e-4);
}

TEST(Rng, BelowCoversRangeEvenly) {
  Rng rng(9);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) counts[rng.below(3)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // ~5 sd of a binomial(30000, 1/3)
}

TEST(Rng, NormalHasUnitMoments) {
  Rng rng(11);
  double s = 0, s2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.02);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

TEST(Rng, SavedStateRestoresTheStream) {
  Rng rng(5);
  rng.next_u64();
  const Rng::State saved = rng.state();
  const auto x = rng.next_u64();
  rng.set_state(saved);
  EXPECT_EQ(rng.next_u64(), x);
}

TEST(DeriveSeed, StreamsDifferAndAreStable) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_NE(derive_named_seed(1, "world", 0), derive_named_seed(1, "learner", 0));
  EXPECT_NE(derive_named_seed(1, "world", 3), derive_named_seed(1, "world", 4));
  // Pinned: outputs of every seeded run depend on this mapping never changing.
  EXPECT_EQ(derive_seed(0, 0), 8468297219712610898ull);
}

}  // namespace
}  // namespace satsim
