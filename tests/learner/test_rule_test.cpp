#include "learner/test_rule.h"

#include <gtest/gtest.h>

#include "learner/q_learner.h"

namespace satsim::learner {
namespace {

// One state whose rows are set by hand; no tremble, so the tables stay as written.
SatisficingLearner with_rows(const double (&g)[4], const double (&l)[4]) {
  LearnerParams p;
  p.tremble_H = 0.0;
  SatisficingLearner learner(1, 4, p);
  for (ActionId a = 0; a < 4; ++a) {
    learner.tables().g(0, a) = g[a];
    learner.tables().l(0, a) = l[a];
  }
  return learner;
}

TEST(TestRule, NamesAndParsing) {
  EXPECT_EQ(test_rule_name(SatisficingTestRule::Uniform), "uniform");
  EXPECT_EQ(test_rule_name(SatisficingTestRule::LargestMargin), "largest_margin");
  EXPECT_EQ(parse_test_rule("largest_margin"), SatisficingTestRule::LargestMargin);
  EXPECT_EQ(parse_test_rule("uniform"), SatisficingTestRule::Uniform);
  EXPECT_EQ(parse_test_rule("Uniform"), std::nullopt);
}

// G = 4 3 2 1 and L = 3 1 3 3: mu_A = 0.4 0.3 0.2 0.1, mu_R = 0.3 0.1 0.3 0.3. Actions 0 and 1
// are satisficing and neither dominates the other (0 is more acceptable, 1 less rejectable),
// so the strongly satisficing set is {0, 1}; the margins are 0.1 and 0.2.
TEST(TestRule, LargestMarginTakesTheSetsBestMarginWhereUniformTakesEitherMember) {
  const SatisficingLearner learner = with_rows({4, 3, 2, 1}, {3, 1, 3, 3});
  ASSERT_EQ(learner.strongly_satisficing(0), 0b0011u);
  Rng rng(11);
  int uniform[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    Rng before = rng;
    EXPECT_EQ(test_action(learner, 0, rng, SatisficingTestRule::LargestMargin), 1u);
    before.below(2);
    ASSERT_EQ(rng, before);  // one draw, as the uniform rule takes
    ++uniform[test_action(learner, 0, rng, SatisficingTestRule::Uniform)];
  }
  EXPECT_NEAR(uniform[0] / 4000.0, 0.5, 0.03);
  EXPECT_EQ(uniform[0] + uniform[1], 4000);
}

// G = 3 3 2 2 and L = 1 1 4 4: actions 0 and 1 are the same pair (0.3, 0.1), both strongly
// satisficing with the same margin, so the largest-margin rule draws between them.
TEST(TestRule, EqualMarginsAreDrawnUniformly) {
  const SatisficingLearner learner = with_rows({3, 3, 2, 2}, {1, 1, 4, 4});
  Rng rng(3);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) ++counts[test_action(learner, 0, rng, SatisficingTestRule::LargestMargin)];
  EXPECT_EQ(counts[2] + counts[3], 0);
  EXPECT_NEAR(counts[0] / 4000.0, 0.5, 0.03);
}

TEST(TestRule, OtherLearnersTakeTheirOwnTestActionUnderEitherRule) {
  QLearner q(1, 4, LearnerParams{}, Algorithm::Greedy);
  q.tables().q(0, 2) = 1.0;  // the one largest Q
  Rng rng(5);
  EXPECT_EQ(test_action(q, 0, rng, SatisficingTestRule::LargestMargin), 2u);
  EXPECT_EQ(test_action(q, 0, rng, SatisficingTestRule::Uniform), 2u);
}

}  // namespace
}  // namespace satsim::learner
