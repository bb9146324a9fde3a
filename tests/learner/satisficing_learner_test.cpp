#include "learner/satisficing_learner.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace satsim::learner {
namespace {

LearnerParams no_tremble() {
  LearnerParams p;
  p.tremble_H = 0.0;
  return p;
}

void set_row(Tables& t, StateId s, const double (&g)[4], const double (&l)[4]) {
  for (ActionId a = 0; a < 4; ++a) {
    t.g(s, a) = g[a];
    t.l(s, a) = l[a];
  }
}

TEST(SatisficingLearner, StartsWithGEqualsLEqualsOneAndEveryActionExplorable) {
  const SatisficingLearner learner(5, 4, LearnerParams{});
  for (double v : learner.tables().g_values()) EXPECT_EQ(v, 1.0);
  for (double v : learner.tables().l_values()) EXPECT_EQ(v, 1.0);
  EXPECT_EQ(learner.exploration_set_size(3), 4u);
  EXPECT_EQ(learner.alpha(), 0.5);
  EXPECT_EQ(learner.tremble(), 0.001);
}

TEST(SatisficingLearner, BeginEpochSetsAlphaAndTremble) {
  SatisficingLearner learner(1, 4, LearnerParams{});
  learner.begin_epoch(10000);
  EXPECT_DOUBLE_EQ(learner.alpha(), 0.125);
  learner.begin_epoch(1000);
  EXPECT_NEAR(learner.tremble(), 3.6769542477096376e-4, 1e-18);
}

TEST(SatisficingLearner, HandWorkedUpdateThroughTheLearner) {
  SatisficingLearner learner(2, 4, no_tremble());
  set_row(learner.tables(), 1, {2, 1, 1, 0}, {1, 1, 2, 0});  // v' = a0 (see gain_loss_update_test)
  Rng rng(5);
  learner.begin_epoch(0);  // alpha 0.5
  learner.update(0, 1, -1.0, 1, false, rng);
  EXPECT_DOUBLE_EQ(learner.tables().g(0, 1), 1.45);   // 0.5 + 0.5 * 0.95 * 2
  EXPECT_DOUBLE_EQ(learner.tables().l(0, 1), 1.475);  // 0.5 + 0.5 * (1 + 0.95 * 1)
}

TEST(SatisficingLearner, Figure1CellExploresOnlyUp) {
  SatisficingLearner learner(1, 4, LearnerParams{});
  set_row(learner.tables(), 0, {3.5, 0.125, 0.125, 0.25}, {0.25, 1.5, 1.5, 0.75});
  EXPECT_EQ(learner.exploration_set_size(0), 1u);
  Rng rng(9);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(learner.explore(0, rng), 0u);
    EXPECT_EQ(learner.test_action(0, rng), 0u);
  }
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1] + p[2] + p[3], 0.0);
}

TEST(SatisficingLearner, ExploresUniformlyOverTheStronglySatisficingSet) {
  SatisficingLearner learner(1, 4, LearnerParams{});
  set_row(learner.tables(), 0, {2, 1, 1, 0}, {1, 1, 2, 0});  // strongly satisficing {a0, a3}
  Rng rng(11);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) ++counts[learner.explore(0, rng)];
  EXPECT_EQ(counts[1] + counts[2], 0);
  EXPECT_NEAR(counts[0] / 20000.0, 0.5, 0.012);
  EXPECT_EQ(learner.exploration_set_size(0), 2u);
}

// explore() reuses the set update() computed at the next state; it must always equal a
// fresh computation, including when the update changed that very state (next == s).
TEST(SatisficingLearner, ExploreMatchesAFreshComputationOfTheSet) {
  SatisficingLearner learner(3, 4, LearnerParams{});
  Rng rng(12), world(13);
  StateId s = 0;
  for (int step = 0; step < 5000; ++step) {
    Rng copy = rng;
    const ActionMask fresh = learner.strongly_satisficing(s);
    const ActionId expected = nth_member(fresh, copy.below(set_size(fresh)));
    const ActionId a = learner.explore(s, rng);
    ASSERT_EQ(a, expected) << "step " << step;
    // A small world where action 3 is a collision that stays put and action 0 rewards.
    const StateId next = a == 3 ? s : world.below(3);
    const double reward = a == 3 ? -1.0 : (a == 0 && s == 2 ? 1.0 : 0.0);
    learner.update(s, a, reward, next, false, rng);
    s = next;
  }
}

TEST(SatisficingLearner, PreferredActionFollowsSection52) {
  SatisficingLearner learner(1, 4, LearnerParams{});
  EXPECT_EQ(learner.preferred_action(0, 2), 2u);  // all equal: everything strongly satisficing
  set_row(learner.tables(), 0, {2, 1, 1, 0}, {1, 1, 2, 0});  // strongly satisficing {a0, a3}
  EXPECT_EQ(learner.preferred_action(0, 3), 3u);
  EXPECT_EQ(learner.preferred_action(0, 2), 0u);  // a2 not satisficing: most acceptable a0
}

TEST(SatisficingLearner, RejectsInvalidParamsAndSizes) {
  LearnerParams bad;
  bad.gamma = -0.1;
  EXPECT_THROW(SatisficingLearner(4, 4, bad), std::invalid_argument);
  EXPECT_THROW(SatisficingLearner(4, 9, LearnerParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::learner

namespace satsim::learner {
namespace {

// Editing through tables() after an update must be seen by the next explore().
TEST(SatisficingLearner, ExploreSeesEditsMadeThroughTables) {
  SatisficingLearner learner(2, 4, LearnerParams{});
  Rng rng(14);
  learner.update(0, 1, 0.0, 1, false, rng);  // computes (and keeps) the set of state 1: all four
  Tables& tables = learner.tables();         // now make state 1 the Figure 1 cell: only a0
  for (ActionId a = 0; a < 4; ++a) {
    tables.g(1, a) = a == 0 ? 3.5 : 0.125;
    tables.l(1, a) = a == 0 ? 0.25 : 1.5;
  }
  for (int i = 0; i < 20; ++i) EXPECT_EQ(learner.explore(1, rng), 0u);
}

}  // namespace
}  // namespace satsim::learner
