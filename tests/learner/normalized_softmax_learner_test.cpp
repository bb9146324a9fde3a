#include "learner/normalized_softmax_learner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learner/satisficing_learner.h"

namespace satsim::learner {
namespace {

void set_row(Tables& t, StateId s, const double (&g)[4], const double (&l)[4]) {
  for (ActionId a = 0; a < 4; ++a) {
    t.g(s, a) = g[a];
    t.l(s, a) = l[a];
  }
}

TEST(NormalizedSoftmaxLearner, BoltzmannOnMuAMinusMuR) {
  NormalizedSoftmaxLearner learner(1, 4, LearnerParams{});  // tau 0.1
  set_row(learner.tables(), 0, {2, 1, 1, 0}, {1, 1, 2, 0});
  // mu_A = (0.5, 0.25, 0.25, 0), mu_R = (0.25, 0.25, 0.5, 0): margins (0.25, 0, -0.25, 0).
  const ActionValues m = learner.margins(0);
  EXPECT_EQ(m[0], 0.25);
  EXPECT_EQ(m[2], -0.25);
  // Weights e^0, e^-2.5, e^-5, e^-2.5 -> 0.85404, 0.07010, 0.00575, 0.07010.
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.8540381034336485, 1e-14);
  EXPECT_NEAR(p[1], 0.07010371654510818, 1e-14);
  EXPECT_NEAR(p[2], 0.0057544634761353955, 1e-14);
  EXPECT_EQ(learner.exploration_set_size(0), 3u);  // a2 is below 0.01
  Rng rng(4);
  EXPECT_EQ(learner.test_action(0, rng), 0u);
}

TEST(NormalizedSoftmaxLearner, TestActionBreaksMarginTiesRandomly) {
  NormalizedSoftmaxLearner learner(1, 4, LearnerParams{});  // all margins 0 at start
  Rng rng(8);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 8000; ++i) ++counts[learner.test_action(0, rng)];
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(counts[a] / 8000.0, 0.25, 0.02);
}

// The ablation changes exploration only: fed the same transitions and the same random
// stream, its G and L match satisficing Q-learning's bit for bit.
TEST(NormalizedSoftmaxLearner, LearnsGAndLExactlyAsSatisficing) {
  NormalizedSoftmaxLearner ablation(4, 4, LearnerParams{});
  SatisficingLearner satisficing(4, 4, LearnerParams{});
  Rng rng_a(21), rng_b(21), world(22);
  for (std::uint64_t epoch = 0; epoch < 50; ++epoch) {
    ablation.begin_epoch(epoch);
    satisficing.begin_epoch(epoch);
    for (int step = 0; step < 20; ++step) {
      const StateId s = world.below(4), next = world.below(4);
      const ActionId a = world.below(4);
      const double reward = a == 3 ? -1.0 : (next == 3 ? 1.0 : 0.0);
      ablation.update(s, a, reward, next, next == 3, rng_a);
      satisficing.update(s, a, reward, next, next == 3, rng_b);
    }
  }
  EXPECT_EQ(ablation.tables(), satisficing.tables());
}

}  // namespace
}  // namespace satsim::learner
