#include "learner/normalized_softmax_learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "learner/boltzmann.h"
#include "learner/satisficing_learner.h"

namespace satsim::learner {
namespace {

void set_row(Tables& t, StateId s, const double (&g)[4], const double (&l)[4]) {
  for (ActionId a = 0; a < 4; ++a) {
    t.g(s, a) = g[a];
    t.l(s, a) = l[a];
  }
}

// The paper's form: the greedy-probability softmax of the softmax Q-learner on the margins.
TEST(NormalizedSoftmaxLearner, TwoActionsGreedyMarginGetsTheGreedyProbability) {
  NormalizedSoftmaxLearner learner(1, 2, LearnerParams{});  // greedy_probability 0.925
  learner.tables().g(0, 0) = 3;
  learner.tables().g(0, 1) = 1;
  learner.tables().l(0, 0) = 1;
  learner.tables().l(0, 1) = 3;
  // mu_A = (0.75, 0.25), mu_R = (0.25, 0.75): margins (0.5, -0.5), a gap d = 1. With one
  // other action, e^(-beta d) = 0.075 / 0.925, so beta = ln(37/3) = 2.5123 (tau 0.398).
  const ActionValues m = learner.margins(0);
  EXPECT_EQ(m[0], 0.5);
  EXPECT_EQ(m[1], -0.5);
  EXPECT_NEAR(GreedySoftmax(0.925).inverse_temperature({m.data(), 2}), std::log(37.0 / 3.0), 1e-12);
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.925, 1e-12);
  EXPECT_NEAR(p[1], 0.075, 1e-12);
}

TEST(NormalizedSoftmaxLearner, ThreeActionsTemperatureSolvedPerState) {
  NormalizedSoftmaxLearner learner(1, 3, LearnerParams{});
  const double g[3] = {2, 1, 1}, l[3] = {1, 1, 2};
  for (ActionId a = 0; a < 3; ++a) {
    learner.tables().g(0, a) = g[a];
    learner.tables().l(0, a) = l[a];
  }
  // mu_A = (0.5, 0.25, 0.25), mu_R = (0.25, 0.25, 0.5): margins (0.25, 0, -0.25), gaps
  // 0.25 and 0.5 below the greedy a0. With x = e^(-beta/4), x + x^2 = 0.075/0.925 = 3/37,
  // so x = (7/sqrt(37) - 1)/2 = 0.075396, beta = -4 ln x = 10.340 (tau 0.0967), and
  // P = (0.925, 0.925 x, 0.925 x^2) = (0.925, 0.069742, 0.005258).
  const ActionValues m = learner.margins(0);
  EXPECT_NEAR(GreedySoftmax(0.925).inverse_temperature({m.data(), 3}), 10.339980053780655, 1e-9);
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.925, 1e-12);
  EXPECT_NEAR(p[1], 0.06974172140109423, 1e-12);
  EXPECT_NEAR(p[2], 0.005258278598905779, 1e-12);
  EXPECT_EQ(learner.exploration_set_size(0), 2u);  // a2 is below 0.01
  // explore draws from the same distribution: a0 about 92.5 % of the time.
  Rng rng(5);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) ++counts[learner.explore(0, rng)];
  EXPECT_NEAR(counts[0] / 20000.0, 0.925, 0.006);
  EXPECT_NEAR(counts[1] / 20000.0, 0.0697, 0.006);
  Rng test_rng(4);
  EXPECT_EQ(learner.test_action(0, test_rng), 0u);
}

TEST(NormalizedSoftmaxLearner, AllMarginsEqualExploresUniformly) {
  NormalizedSoftmaxLearner learner(1, 4, LearnerParams{});  // G = L = 1: every margin 0
  const ActionValues p = learner.behaviour_probabilities(0);
  for (ActionId a = 0; a < 4; ++a) EXPECT_EQ(p[a], 0.25);
  EXPECT_EQ(learner.exploration_set_size(0), 4u);
}

// The alternative, normalized_boltzmann: the fixed temperature, whatever the margins' gaps.
TEST(NormalizedSoftmaxLearner, BoltzmannAlternativeUsesTheFixedTemperature) {
  NormalizedSoftmaxLearner learner(1, 4, LearnerParams{}, Algorithm::NormalizedBoltzmann);  // tau 0.1
  EXPECT_EQ(learner.exploration(), Algorithm::NormalizedBoltzmann);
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

TEST(NormalizedSoftmaxLearner, DefaultOnTheSameRowGivesTheGreedyProbability) {
  NormalizedSoftmaxLearner learner(1, 4, LearnerParams{});
  EXPECT_EQ(learner.exploration(), Algorithm::NormalizedSoftmax);
  set_row(learner.tables(), 0, {2, 1, 1, 0}, {1, 1, 2, 0});
  // Margins (0.25, 0, -0.25, 0): gaps 0.25, 0.5, 0.25. With x = e^(-beta/4),
  // 2x + x^2 = 3/37, so x = sqrt(40/37) - 1 = 0.039750 and P = (0.925, 0.925 x, 0.925 x^2, 0.925 x).
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.925, 1e-12);
  EXPECT_NEAR(p[1], 0.03676920308356723, 1e-12);
  EXPECT_NEAR(p[2], 0.0014615938328655241, 1e-12);
  EXPECT_NEAR(p[3], 0.03676920308356723, 1e-12);
}

TEST(NormalizedSoftmaxLearner, RejectsOtherExplorations) {
  EXPECT_THROW(NormalizedSoftmaxLearner(4, 4, LearnerParams{}, Algorithm::Softmax), std::invalid_argument);
  EXPECT_THROW(NormalizedSoftmaxLearner(4, 4, LearnerParams{}, Algorithm::Satisficing), std::invalid_argument);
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
