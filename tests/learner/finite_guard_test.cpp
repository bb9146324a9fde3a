#include "learner/finite_guard.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"

namespace satsim::learner {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The message check_finite_update throws after one update, or "" when it does not.
template <class Learner>
std::string message_after_update(Learner& learner, StateId s, ActionId a, double reward) {
  Rng rng(1);
  learner.begin_epoch(7);
  learner.update(s, a, reward, 1, false, rng);
  try {
    check_finite_update(learner.tables(), s, a, [] { return std::string("epoch 7"); });
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

LearnerParams no_tremble() {
  LearnerParams p;
  p.tremble_H = 0.0;
  return p;
}

TEST(FiniteGuard, InfiniteRewardIsReportedInG) {
  SatisficingLearner learner(2, 3, no_tremble());
  EXPECT_EQ(message_after_update(learner, 0, 2, kInf), "epoch 7: table G at state 0, action 2 is inf");
}

TEST(FiniteGuard, InfinitePenaltyIsReportedInL) {
  SatisficingLearner learner(2, 3, no_tremble());
  // L gets max(0, -r) = +inf.
  EXPECT_EQ(message_after_update(learner, 1, 0, -kInf), "epoch 7: table L at state 1, action 0 is inf");
}

TEST(FiniteGuard, NanRewardIsReportedInQ) {
  QLearner learner(2, 4, LearnerParams{}, Algorithm::Greedy);
  EXPECT_EQ(message_after_update(learner, 0, 3, kNan), "epoch 7: table Q at state 0, action 3 is nan");
}

TEST(FiniteGuard, InfiniteRewardIsReportedInQ) {
  QLearner learner(2, 4, LearnerParams{}, Algorithm::Softmax);
  EXPECT_EQ(message_after_update(learner, 1, 1, -kInf), "epoch 7: table Q at state 1, action 1 is -inf");
}

TEST(FiniteGuard, NanRewardIsReportedInG) {
  // (2)-(3) take max(0, r) and max(0, -r), but a NaN reward stays NaN (std::max(0.0, NaN)
  // alone would be 0, "no gain, no loss", and the bad reward would go unseen).
  SatisficingLearner learner(2, 3, no_tremble());
  EXPECT_EQ(message_after_update(learner, 0, 1, kNan), "epoch 7: table G at state 0, action 1 is nan");
}

TEST(FiniteGuard, FiniteUpdateNeverBuildsTheMessage) {
  SatisficingLearner learner(2, 3, no_tremble());
  Rng rng(1);
  learner.begin_epoch(0);
  learner.update(0, 0, 1e300, 1, false, rng);
  bool called = false;
  check_finite_update(learner.tables(), 0, 0, [&] {
    called = true;
    return std::string();
  });
  EXPECT_FALSE(called);
}

TEST(FiniteGuard, LooksAtTheWholeLRowTheTrembleWrote) {
  Tables t(2, 3, TableKind::GainLoss, 1.0);
  t.l(1, 2) = kInf;
  const auto bad = non_finite_entry(t, 1, 0);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(describe(*bad), "table L at state 1, action 2 is inf");
  EXPECT_FALSE(non_finite_entry(t, 0, 2).has_value());  // another state's row is not checked
}

TEST(FiniteGuard, GIsNamedBeforeL) {
  Tables t(1, 2, TableKind::GainLoss, 1.0);
  t.g(0, 1) = kNan;
  t.l(0, 1) = kNan;
  ASSERT_TRUE(non_finite_entry(t, 0, 1).has_value());
  EXPECT_EQ(describe(*non_finite_entry(t, 0, 1)), "table G at state 0, action 1 is nan");
}

TEST(FiniteGuard, QTableChecksOnlyTheUpdatedPair) {
  Tables t(1, 4, TableKind::Q, 0.0);
  t.q(0, 3) = kInf;
  EXPECT_FALSE(non_finite_entry(t, 0, 2).has_value());
  EXPECT_EQ(describe(*non_finite_entry(t, 0, 3)), "table Q at state 0, action 3 is inf");
}

}  // namespace
}  // namespace satsim::learner

namespace satsim::learner {
namespace {

TEST(DeferredFiniteCheck, ChecksTheArmedEntryOnceAndOnlyWhenArmed) {
  Tables t(2, 3, TableKind::GainLoss, 1.0);
  DeferredFiniteCheck deferred;
  auto where = [] { return std::string("epoch 4"); };
  t.g(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(deferred.check(t, where));  // not armed: nothing to check
  deferred.arm(0, 1);
  EXPECT_NO_THROW(deferred.check(t, where));  // (0, 1) is finite; the poisoned entry is elsewhere
  deferred.arm(1, 2);
  try {
    deferred.check(t, where);
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "epoch 4: table G at state 1, action 2 is inf");
  }
  EXPECT_NO_THROW(deferred.check(t, where));  // disarmed by the check
}

}  // namespace
}  // namespace satsim::learner
