#include "learner/gain_loss_update.h"

#include <gtest/gtest.h>

#include <cmath>

namespace satsim::learner {
namespace {

// Two states, four actions, G = L = 1, and the next state's row set so that v' (6) is
// neither the argmin of L nor any single-table choice:
//   G(1, .) = (2, 1, 1, 0) -> mu_A = (0.5, 0.25, 0.25, 0)
//   L(1, .) = (1, 1, 2, 0) -> mu_R = (0.25, 0.25, 0.5, 0)
//   strongly satisficing = {a0, a3}, margins 0.25 and 0 -> v' = a0: G(v') = 2, L(v') = 1.
// (A Q-style min over L would use L(a3) = 0 instead.)
Tables hand_worked_tables() {
  Tables t(2, 4, TableKind::GainLoss, 1.0);
  const double g1[4] = {2, 1, 1, 0}, l1[4] = {1, 1, 2, 0};
  for (ActionId a = 0; a < 4; ++a) {
    t.g(1, a) = g1[a];
    t.l(1, a) = l1[a];
  }
  return t;
}

constexpr GainLossStep kNoTremble{0.5, 0.95, 0.0, 1.0};  // alpha, gamma, tremble, q

TEST(GainLossUpdate, PenaltyUsesTheSameFutureActionForGAndL) {
  Tables t = hand_worked_tables();
  Rng rng(1);
  const ActionMask next_set = update_gain_loss(t, kNoTremble, 0, 1, -1.0, 1, false, rng);
  // (2): G = 0.5 * 1 + 0.5 * (max(0, -1) + 0.95 * G(a0, 1) = 0 + 0.95 * 2 = 1.9) = 1.45
  EXPECT_DOUBLE_EQ(t.g(0, 1), 1.45);
  // (3): L = 0.5 * 1 + 0.5 * (max(0, 1) + 0.95 * L(a0, 1) = 1 + 0.95 * 1 = 1.95) = 1.475
  EXPECT_DOUBLE_EQ(t.l(0, 1), 1.475);
  EXPECT_EQ(next_set, 0b1001u);
  // Nothing else moved.
  EXPECT_EQ(t.g(0, 0), 1.0);
  EXPECT_EQ(t.l(0, 2), 1.0);
  EXPECT_EQ(t.g(1, 0), 2.0);
  EXPECT_EQ(rng, Rng(1));  // no tremble, no draws
}

TEST(GainLossUpdate, RewardGoesToGOnly) {
  Tables t = hand_worked_tables();
  Rng rng(1);
  update_gain_loss(t, kNoTremble, 0, 2, 1.0, 1, false, rng);
  // G = 0.5 + 0.5 * (1 + 0.95 * 2) = 0.5 + 1.45 = 1.95
  EXPECT_DOUBLE_EQ(t.g(0, 2), 1.95);
  // L = 0.5 + 0.5 * (0 + 0.95 * 1) = 0.5 + 0.475 = 0.975
  EXPECT_DOUBLE_EQ(t.l(0, 2), 0.975);
}

TEST(GainLossUpdate, TerminalNextStateContributesNoFutureValue) {
  Tables t = hand_worked_tables();
  t.g(1, 0) = 100.0;  // would dominate any future term
  t.l(1, 0) = 100.0;
  Rng rng(1);
  EXPECT_EQ(update_gain_loss(t, kNoTremble, 0, 0, 1.0, 1, true, rng), 0u);
  EXPECT_DOUBLE_EQ(t.g(0, 0), 1.0);  // 0.5 * 1 + 0.5 * 1
  EXPECT_DOUBLE_EQ(t.l(0, 0), 0.5);  // 0.5 * 1 + 0.5 * 0
  update_gain_loss(t, kNoTremble, 0, 3, -1.0, 1, true, rng);
  EXPECT_DOUBLE_EQ(t.g(0, 3), 0.5);
  EXPECT_DOUBLE_EQ(t.l(0, 3), 1.0);
}

TEST(GainLossUpdate, TrembleRaisesEveryLOfTheStateWithinZeroToH) {
  Tables t = hand_worked_tables();
  const GainLossStep step{0.5, 0.95, 0.01, 1.0};
  Rng rng(7), expected_draws(7);
  update_gain_loss(t, step, 0, 1, -1.0, 1, false, rng);
  // L(0, 1) = 1.475 from the update, then every action gets its own 0.01 * U[0, 1).
  const double before[4] = {1.0, 1.475, 1.0, 1.0};
  for (ActionId a = 0; a < 4; ++a) {
    const double eta = 0.01 * expected_draws.uniform01();
    EXPECT_EQ(t.l(0, a), before[a] + eta) << "action " << a;
    EXPECT_GE(t.l(0, a) - before[a], 0.0);
    EXPECT_LT(t.l(0, a) - before[a], 0.01);
  }
  EXPECT_EQ(rng, expected_draws);  // exactly one draw per action
  // Other state and G untouched by the tremble.
  EXPECT_EQ(t.l(1, 2), 2.0);
  EXPECT_EQ(t.g(0, 0), 1.0);
}

TEST(GainLossUpdate, TrembleOnlyEverRaisesL) {
  Tables t(1, 4, TableKind::GainLoss, 1.0);
  const GainLossStep step{0.0, 0.95, 0.001, 1.0};  // alpha 0: the update itself is a no-op
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Tables before = t;
    update_gain_loss(t, step, 0, static_cast<ActionId>(i % 4), 0.0, 0, false, rng);
    for (ActionId a = 0; a < 4; ++a) {
      const double eta = t.l(0, a) - before.l(0, a);
      EXPECT_GE(eta, 0.0);
      EXPECT_LE(eta, 0.001 * (1.0 + 1e-9));
    }
  }
}

TEST(GainLossUpdate, TinyResultsAreFlushedToZero) {
  Tables t(1, 2, TableKind::GainLoss, 1e-260);
  Rng rng(1);
  update_gain_loss(t, kNoTremble, 0, 0, 0.0, 0, true, rng);
  EXPECT_EQ(t.g(0, 0), 0.0);  // 0.5e-260 < 1e-250
  EXPECT_EQ(t.l(0, 0), 0.0);
  EXPECT_EQ(t.g(0, 1), 1e-260);  // untouched
}


// Why the Section 5 pedal locks into its first choice (scenarios/README.md, "The Section 5
// replication"): in a reward-rich world without penalties, one decision that earns nothing
// itself but leads to a rewarded state leaves that action the only strongly satisficing one.
// State 1 (the successor) already rewards a0: G(1, .) = (2, 1, 1), L(1, .) = (1, 1, 1), so
// mu_A = (0.5, 0.25, 0.25) >= mu_R = 1/3 only for a0 -> v' = a0, G(v') = 2, L(v') = 1.
// In state 0 (G = L = 1) the large force a2 is tried once with r = 0, alpha 0.1, gamma 0.95:
//   G(0, a2) = 0.9 * 1 + 0.1 * (0 + 0.95 * 2) = 1.09,   L(0, a2) = 0.9 * 1 + 0.1 * 0.95 * 1 = 0.995
//   mu_A(0, .) = (1, 1, 1.09) / 3.09  = (0.32362, 0.32362, 0.35275)
//   mu_R(0, .) = (1, 1, 0.995) / 2.995 = (0.33389, 0.33389, 0.33222)
// a0 and a1 (untried) now have mu_A < mu_R: only a2 is satisficing, so only a2 is ever
// explored again, although a0 would have earned the reward.
TEST(GainLossUpdate, RewardRichLockIn_OneUnrewardedTryLeavesOnlyTheTriedAction) {
  Tables t(2, 3, TableKind::GainLoss, 1.0);
  t.g(1, 0) = 2.0;
  Rng rng(1);
  const GainLossStep step{0.1, 0.95, 0.0, 1.0};
  EXPECT_EQ(update_gain_loss(t, step, 0, 2, 0.0, 1, false, rng), 0b001u);  // S(theta') = {a0}
  EXPECT_DOUBLE_EQ(t.g(0, 2), 1.09);
  EXPECT_DOUBLE_EQ(t.l(0, 2), 0.995);
  const ActionValues muA = normalise(t.g_row(0)), muR = normalise(t.l_row(0));
  EXPECT_NEAR(muA[0], 1.0 / 3.09, 1e-15);
  EXPECT_NEAR(muA[2], 1.09 / 3.09, 1e-15);
  EXPECT_NEAR(muR[0], 1.0 / 2.995, 1e-15);
  EXPECT_NEAR(muR[2], 0.995 / 2.995, 1e-15);
  EXPECT_EQ(strongly_satisficing_set({muA.data(), 3}, {muR.data(), 3}, 1.0), 0b100u);
  // The Section 5.2 test rule then pushes: a0 ("no force") is not satisficing.
  EXPECT_EQ(preferred_or_most_acceptable({muA.data(), 3}, {muR.data(), 3}, 1.0, 0), 2u);

  // Tried again and again with the same successor, a2 converges to G* = 0.19 / 0.1 = 1.9 and
  // L* = 0.095 / 0.1 = 0.95, mu_A = 1.9 / 3.9 = 0.487 > mu_R = 0.95 / 2.95 = 0.322: the lock is
  // permanent, since nothing ever updates a0 or a1.
  for (int i = 0; i < 2000; ++i) update_gain_loss(t, step, 0, 2, 0.0, 1, false, rng);
  EXPECT_NEAR(t.g(0, 2), 1.9, 1e-12);
  EXPECT_NEAR(t.l(0, 2), 0.95, 1e-12);
  const ActionValues muA2 = normalise(t.g_row(0)), muR2 = normalise(t.l_row(0));
  EXPECT_EQ(strongly_satisficing_set({muA2.data(), 3}, {muR2.data(), 3}, 1.0), 0b100u);
  EXPECT_EQ(t.g(0, 0), 1.0);
  EXPECT_EQ(t.l(0, 0), 1.0);
}

TEST(GainLossUpdate, ANanRewardReachesBothTablesSoTheFiniteGuardSeesIt) {
  // std::max(0.0, NaN) is 0.0: before, a NaN reward was learned as no reward and no
  // penalty, G = 0.5 * 1 + 0.5 * 0.95 * 2 = 1.45, and the finite guard never fired.
  Tables t = hand_worked_tables();
  Rng rng(1);
  update_gain_loss(t, kNoTremble, 0, 1, std::nan(""), 1, false, rng);
  EXPECT_TRUE(std::isnan(t.g(0, 1)));
  EXPECT_TRUE(std::isnan(t.l(0, 1)));
  EXPECT_EQ(t.g(0, 0), 1.0);  // only the updated entry
}

TEST(GainLossUpdate, RewardAndPenaltyPartsAreMaxWithZeroForEveryOtherNumber) {
  for (double r : {-HUGE_VAL, -2.5, -1.0, -0.0, 0.0, 1e-300, 1.0, 7.0, HUGE_VAL}) {
    EXPECT_EQ(reward_part(r), std::max(0.0, r)) << r;
    EXPECT_EQ(penalty_part(r), std::max(0.0, -r)) << r;
  }
}

}  // namespace
}  // namespace satsim::learner
