#include "learner/policy.h"

#include <gtest/gtest.h>

#include <array>

#include "learner/satisficing_learner.h"

namespace satsim::learner {
namespace {

void set_row(Tables& t, StateId s, std::array<double, 3> g, std::array<double, 3> l) {
  for (ActionId a = 0; a < 3; ++a) {
    t.g(s, a) = g[a];
    t.l(s, a) = l[a];
  }
}

// Section 5.2: "no force" when strongly satisficing, else the satisficing action of maximal mu_A.
TEST(PreferredOrMostAcceptablePolicy, NoForceUnlessAnotherActionIsJustified) {
  Tables t(81, 3, TableKind::GainLoss, 1.0);
  // State 0 stays uniform: all three tie, none dominates, "no force" is strongly satisficing.
  // State 1: mu_A = .25 .5 .25, mu_R = .5 .25 .25 -> S = {1, 2}; the most acceptable is 1.
  set_row(t, 1, {1, 2, 1}, {2, 1, 1});
  // State 2: mu_A = .2 .2 .6, mu_R = .6 .2 .2 -> S = {1, 2}; the most acceptable is 2 (large).
  set_row(t, 2, {1, 1, 3}, {3, 1, 1});
  // State 3: mu_A = .6 .2 .2, mu_R = 1/3 each -> S = {0}: no force.
  set_row(t, 3, {3, 1, 1}, {1, 1, 1});
  // State 4: mu_A = 1/3 1/2 1/6, mu_R = 1/3 each -> S = {0, 1}; 0 is satisficing but dominated
  // by 1 (more acceptable, equally rejectable), so the rule picks 1.
  set_row(t, 4, {2, 3, 1}, {1, 1, 1});
  // State 5: no force is dominated by large (mu_A .25 < .5, mu_R .5 > .25) and not satisficing.
  set_row(t, 5, {1, 1, 2}, {2, 1, 1});
  const StatePolicy p = preferred_or_most_acceptable_policy(t, 1.0, 0);
  ASSERT_EQ(p.num_states(), 81u);
  EXPECT_EQ(p(0), 0u);
  EXPECT_EQ(p(1), 1u);
  EXPECT_EQ(p(2), 2u);
  EXPECT_EQ(p(3), 0u);
  EXPECT_EQ(p(4), 1u);
  EXPECT_EQ(p(5), 2u);
  for (StateId s = 6; s < 81; ++s) EXPECT_EQ(p(s), 0u);
  EXPECT_EQ(p.states_not_choosing(0), 4u);  // states 1, 2, 4, 5 push
}

TEST(PreferredOrMostAcceptablePolicy, ThePreferredActionIsAParameter) {
  Tables t(1, 3, TableKind::GainLoss, 1.0);  // uniform: every action strongly satisficing
  EXPECT_EQ(preferred_or_most_acceptable_policy(t, 1.0, 2)(0), 2u);
}

LearnerParams no_tremble() {
  LearnerParams p;
  p.tremble_H = 0.0;
  return p;
}

TEST(TryEveryActionFirst, TriesEachActionKTimesThenExplores) {
  SatisficingLearner learner(2, 3, no_tremble());
  TryEveryActionFirst behaviour(2, 3, 2);
  Rng rng(7);
  // The first six choices in state 0 try each of the three actions exactly twice.
  for (int i = 0; i < 6; ++i) (void)behaviour(learner, 0, rng);
  for (ActionId a = 0; a < 3; ++a) EXPECT_EQ(behaviour.tries(0, a), 2u);
  EXPECT_EQ(behaviour.visits(0), 6u);
  EXPECT_EQ(behaviour.visits(1), 0u);
  // Then the learner explores: with action 1 the only strongly satisficing one, it is chosen.
  learner.tables().g(0, 1) = 5.0;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(behaviour(learner, 0, rng), 1u);
  EXPECT_EQ(behaviour.tries(0, 1), 6u);
  EXPECT_EQ(behaviour.actions_tried(0), 3u);
  EXPECT_EQ(behaviour.actions_tried(1), 0u);
}

TEST(TryEveryActionFirst, DrawsOncePerChoiceLikeTheLearner) {
  // The random stream advances by one below() per choice in both regimes, so switching k
  // changes which actions are drawn, not how many draws a choice costs.
  SatisficingLearner learner(1, 3, no_tremble());
  TryEveryActionFirst trying(1, 3, 1), exploring(1, 3, 0);
  Rng a(11), b(11), reference(11);
  (void)trying(learner, 0, a);
  (void)exploring(learner, 0, b);
  (void)reference.below(3);
  EXPECT_EQ(a.state(), reference.state());
  EXPECT_EQ(b.state(), reference.state());
}

TEST(TryEveryActionFirst, ZeroTriesIsTheLearnersExploration) {
  SatisficingLearner learner(1, 3, no_tremble());
  TryEveryActionFirst behaviour(1, 3, 0);
  Rng a(3), b(3);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(behaviour(learner, 0, a), learner.explore(0, b));
}

}  // namespace
}  // namespace satsim::learner
