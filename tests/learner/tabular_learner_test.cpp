#include "learner/tabular_learner.h"

#include <gtest/gtest.h>

#include "learner/normalized_softmax_learner.h"
#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"

namespace satsim::learner {
namespace {

static_assert(TabularLearner<SatisficingLearner>);
static_assert(TabularLearner<QLearner>);
static_assert(TabularLearner<NormalizedSoftmaxLearner>);

// A 4x4 grid with deterministic moves (N, E, S, W); leaving the grid is a collision
// (reward -1, stay), cell 15 is the goal (+1, terminal), epochs start at random cells.
template <TabularLearner Learner>
Tables train(Learner learner, std::uint64_t seed, int epochs) {
  Rng learner_rng(derive_named_seed(seed, "learner")), world_rng(derive_named_seed(seed, "world"));
  for (int epoch = 0; epoch < epochs; ++epoch) {
    learner.begin_epoch(static_cast<std::uint64_t>(epoch));
    StateId s = world_rng.below(15);
    for (int step = 0; step < 200; ++step) {
      const ActionId a = learner.explore(s, learner_rng);
      const int x = static_cast<int>(s % 4) + (a == 1) - (a == 3), y = static_cast<int>(s / 4) + (a == 0) - (a == 2);
      const bool collision = x < 0 || x > 3 || y < 0 || y > 3;
      const StateId next = collision ? s : static_cast<StateId>(y * 4 + x);
      const bool goal = next == 15;
      learner.update(s, a, goal ? 1.0 : (collision ? -1.0 : 0.0), next, goal, learner_rng);
      if (goal) break;
      s = next;
    }
  }
  return learner.tables();
}

TEST(TabularLearner, SameSeedSameTablesDifferentSeedDifferentTables) {
  const LearnerParams p;
  EXPECT_EQ(train(SatisficingLearner(16, 4, p), 1, 300), train(SatisficingLearner(16, 4, p), 1, 300));
  EXPECT_NE(train(SatisficingLearner(16, 4, p), 1, 300), train(SatisficingLearner(16, 4, p), 2, 300));
  EXPECT_EQ(train(NormalizedSoftmaxLearner(16, 4, p), 3, 300), train(NormalizedSoftmaxLearner(16, 4, p), 3, 300));
  for (Algorithm a : {Algorithm::Softmax, Algorithm::Boltzmann, Algorithm::EpsilonGreedy, Algorithm::Greedy}) {
    EXPECT_EQ(train(QLearner(16, 4, p, a), 4, 300), train(QLearner(16, 4, p, a), 4, 300)) << algorithm_name(a);
  }
}

TEST(TabularLearner, SatisficingLearnsToAvoidTheWallsOfTheGrid) {
  // After training, the corner cell (0, 0) no longer explores the two moves (S, W) that
  // leave the grid: the penalty rule prunes what is obviously bad (Section 3).
  SatisficingLearner learner(16, 4, LearnerParams{});
  learner.tables() = train(SatisficingLearner(16, 4, LearnerParams{}), 5, 2000);
  const ActionMask corner0 = learner.strongly_satisficing(0);  // (0, 0): S and W collide
  EXPECT_FALSE(contains(corner0, 2));
  EXPECT_FALSE(contains(corner0, 3));
}

}  // namespace
}  // namespace satsim::learner
