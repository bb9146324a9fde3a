#include "learner/satisficing_sets.h"

#include <gtest/gtest.h>

#include <vector>

namespace satsim::learner {
namespace {

// Compass actions, as the gridworld numbers them in these examples.
constexpr ActionId kUp = 0, kRight = 1, kDown = 2, kLeft = 3;

using Row = std::vector<double>;

TEST(Normalise, DividesByTheRowSum) {
  const Row g{1.0, 1.0, 2.0, 0.0};  // sum 4
  const ActionValues mu = normalise(g);
  EXPECT_EQ(mu[0], 0.25);
  EXPECT_EQ(mu[1], 0.25);
  EXPECT_EQ(mu[2], 0.5);
  EXPECT_EQ(mu[3], 0.0);
  EXPECT_EQ(mu[4], 0.0);  // past the row: zero
}

TEST(Normalise, ZeroSumGivesTheUniformDistribution) {
  const Row zeros{0.0, 0.0, 0.0, 0.0};
  const ActionValues mu = normalise(zeros);
  for (int a = 0; a < 4; ++a) EXPECT_EQ(mu[a], 0.25);
  EXPECT_EQ(normalise(Row{0.0})[0], 1.0);
}

TEST(Dominance, StrictInAtLeastOneAttributeAndTiesDoNotDominate) {
  EXPECT_TRUE(dominates({0.5, 0.25}, {0.25, 0.25}));   // more acceptable, equally rejectable
  EXPECT_TRUE(dominates({0.25, 0.1}, {0.25, 0.25}));   // equally acceptable, less rejectable
  EXPECT_TRUE(dominates({0.5, 0.1}, {0.25, 0.25}));    // better in both
  EXPECT_FALSE(dominates({0.25, 0.25}, {0.25, 0.25}));  // equal pairs: neither dominates
  EXPECT_FALSE(dominates({0.5, 0.5}, {0.25, 0.25}));    // a trade-off: neither dominates
  EXPECT_FALSE(dominates({0.25, 0.25}, {0.5, 0.5}));
  EXPECT_FALSE(dominates({0.25, 0.25}, {0.5, 0.25}));  // the dominated one does not dominate back
}

// Figure 1, lower-right cell: moving Right or Down hits a wall, Left leads away from the
// goal, Up leads to it. G = (3.5, 0.125, 0.125, 0.25) sums to 4 and L = (0.25, 1.5, 1.5,
// 0.75) sums to 4, so mu_A = (0.875, 0.03125, 0.03125, 0.0625) and mu_R = (0.0625, 0.375,
// 0.375, 0.1875). Only Up has mu_A >= mu_R (Left: 0.0625 < 0.1875).
TEST(SatisficingSets, Figure1LowerRightCellOnlyUpSatisfies) {
  const Row g{3.5, 0.125, 0.125, 0.25}, l{0.25, 1.5, 1.5, 0.75};
  const ActionValues muA = normalise(g), muR = normalise(l);
  EXPECT_EQ(muA[kUp], 0.875);
  EXPECT_EQ(muR[kLeft], 0.1875);
  const std::span<const double> a(muA.data(), 4), r(muR.data(), 4);
  EXPECT_EQ(satisficing_set(a, r, 1.0), ActionMask{1} << kUp);
  EXPECT_EQ(strongly_satisficing_set(a, r, 1.0), ActionMask{1} << kUp);
  EXPECT_EQ(future_action(a, r, 1.0), kUp);
  (void)kRight;
  (void)kDown;
}

// mu_A = (0.5, 0.25, 0.25, 0), mu_R = (0.25, 0.25, 0.5, 0):
//   S: a0 0.5 >= 0.25, a1 0.25 >= 0.25 (equality counts), a2 0.25 < 0.5 out, a3 0 >= 0.
//   a0 dominates a1 (more acceptable, equally rejectable); a3 (0, 0) is the least
//   rejectable, so nothing dominates it. Strongly satisficing = {a0, a3}.
//   (6): margins a0 0.25, a3 0 -> v' = a0.
TEST(SatisficingSets, SmallTableSetsAndFutureAction) {
  const Row muA{0.5, 0.25, 0.25, 0.0}, muR{0.25, 0.25, 0.5, 0.0};
  EXPECT_EQ(satisficing_set(muA, muR, 1.0), 0b1011u);
  EXPECT_EQ(strongly_satisficing_set(muA, muR, 1.0), 0b1001u);
  EXPECT_EQ(future_action(muA, muR, 1.0), 0u);
}

// a0 and a1 are an exact tie (0.4, 0.2); a2 (0.2, 0.2) is dominated by both; a3 (0, 0.4)
// is not satisficing. The tie stays in the set together; (6) takes the lower index.
TEST(SatisficingSets, ExactTiesStayTogetherAndFutureActionTakesTheLowerIndex) {
  const Row muA{0.4, 0.4, 0.2, 0.0}, muR{0.2, 0.2, 0.2, 0.4};
  EXPECT_EQ(satisficing_set(muA, muR, 1.0), 0b0111u);
  EXPECT_EQ(strongly_satisficing_set(muA, muR, 1.0), 0b0011u);
  EXPECT_EQ(future_action(muA, muR, 1.0), 0u);
}

TEST(SatisficingSets, NoInformationMeansEveryActionIsStronglySatisficing) {
  const ActionValues mu = normalise(Row{1.0, 1.0, 1.0, 1.0});
  const std::span<const double> m(mu.data(), 4);
  EXPECT_EQ(strongly_satisficing_set(m, m, 1.0), 0b1111u);
  EXPECT_EQ(future_action(m, m, 1.0), 0u);
}

// With caution q > 1: mu_A = (0.3, 0.3, 0.4, 0), mu_R = 0.25 each.
//   q = 1.2: threshold 0.3 -> S = {a0, a1, a2}; a2 dominates a0, a1 -> {a2}.
//   q = 2: threshold 0.5 -> S empty -> fallback S = all; a2 dominates all -> {a2}.
TEST(SatisficingSets, CautionAboveOneAndTheEmptySetFallback) {
  const Row muA{0.3, 0.3, 0.4, 0.0}, muR{0.25, 0.25, 0.25, 0.25};
  EXPECT_EQ(satisficing_set(muA, muR, 1.2), 0b0111u);
  EXPECT_EQ(strongly_satisficing_set(muA, muR, 1.2), 0b0100u);
  EXPECT_EQ(satisficing_set(muA, muR, 2.0), 0b1111u);
  EXPECT_EQ(strongly_satisficing_set(muA, muR, 2.0), 0b0100u);
  // q = 0: everything satisfices; only the non-dominated a2 is strongly satisficing.
  EXPECT_EQ(satisficing_set(muA, muR, 0.0), 0b1111u);
}

// Section 5.2 rule on the SmallTable example (S = {0, 1, 3}, strongly {0, 3}).
TEST(PreferredOrMostAcceptable, PreferredWhenStronglySatisficingElseMostAcceptable) {
  const Row muA{0.5, 0.25, 0.25, 0.0}, muR{0.25, 0.25, 0.5, 0.0};
  EXPECT_EQ(preferred_or_most_acceptable(muA, muR, 1.0, 3), 3u);  // strongly satisficing: kept
  EXPECT_EQ(preferred_or_most_acceptable(muA, muR, 1.0, 1), 0u);  // satisficing but dominated
  EXPECT_EQ(preferred_or_most_acceptable(muA, muR, 1.0, 2), 0u);  // not satisficing
}

// mu_A = (0.4, 0.4, 0.2, 0), mu_R = (0.3, 0.1, 0.2, 0.4): S = {0, 1, 2}; a1 (0.4, 0.1)
// dominates a2 (0.2, 0.2), so preferred a2 is refused; a0 and a1 tie on mu_A = 0.4 and the
// smaller mu_R (a1) wins.
TEST(PreferredOrMostAcceptable, TiesOnAcceptabilityGoToTheLessRejectable) {
  const Row muA{0.4, 0.4, 0.2, 0.0}, muR{0.3, 0.1, 0.2, 0.4};
  EXPECT_EQ(preferred_or_most_acceptable(muA, muR, 1.0, 2), 1u);
  // A full tie (equal mu_A and mu_R) goes to the lower index.
  const Row tieA{0.4, 0.4, 0.2}, tieR{0.5, 0.5, 0.0};
  EXPECT_EQ(preferred_or_most_acceptable(tieA, tieR, 0.5, 2), 2u);  // a2 (0.2, 0) non-dominated
  EXPECT_EQ(preferred_or_most_acceptable(tieA, tieR, 1.0, 2), 2u);
  const Row tieA2{0.5, 0.5, 0.0}, tieR2{0.25, 0.25, 0.5};
  EXPECT_EQ(preferred_or_most_acceptable(tieA2, tieR2, 1.0, 2), 0u);
}

}  // namespace
}  // namespace satsim::learner
