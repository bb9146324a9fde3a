#include "learner/q_learner.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace satsim::learner {
namespace {

void set_q(Tables& t, StateId s, const double (&q)[4]) {
  for (ActionId a = 0; a < 4; ++a) t.q(s, a) = q[a];
}

TEST(QLearner, StandardUpdateWithMaxOverNextActions) {
  QLearner learner(2, 4, LearnerParams{}, Algorithm::Greedy);
  EXPECT_EQ(learner.tables().q(0, 0), 0.0);  // Q starts at q_initial_value = 0
  set_q(learner.tables(), 1, {0.2, 0.5, -1.0, 0.0});
  Rng rng(1);
  learner.begin_epoch(0);  // alpha 0.5
  learner.update(0, 2, 1.0, 1, false, rng);
  // 0.5 * 0 + 0.5 * (1 + 0.95 * max(0.2, 0.5, -1, 0) = 1.475) = 0.7375
  EXPECT_DOUBLE_EQ(learner.tables().q(0, 2), 0.7375);
  learner.update(0, 3, -1.0, 1, true, rng);  // terminal: 0.5 * 0 + 0.5 * (-1)
  EXPECT_DOUBLE_EQ(learner.tables().q(0, 3), -0.5);
}

TEST(QLearner, SoftmaxGreedyActionHasProbability0925) {
  QLearner learner(1, 4, LearnerParams{}, Algorithm::Softmax);
  set_q(learner.tables(), 0, {1.0, 0.5, 0.2, 0.0});
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.925, 1e-12);
  EXPECT_GT(p[1], p[2]);  // the Boltzmann ranking of the rest
  EXPECT_GT(p[2], p[3]);
  // 0.925, 0.0596, 0.0115, 0.0038: three at or above 0.01.
  EXPECT_EQ(learner.exploration_set_size(0), 3u);
  Rng rng(77);
  int greedy = 0;
  for (int i = 0; i < 100000; ++i) greedy += learner.explore(0, rng) == 0 ? 1 : 0;
  EXPECT_NEAR(greedy / 100000.0, 0.925, 0.003);
}

TEST(QLearner, EpsilonGreedyFrequenciesWithRandomTieBreak) {
  QLearner learner(1, 4, LearnerParams{}, Algorithm::EpsilonGreedy);  // epsilon 0.1
  set_q(learner.tables(), 0, {1.0, 1.0, 0.0, 0.0});
  // Greedy {a0, a1} share 0.9; every action gets 0.1 / 4 = 0.025 more.
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_DOUBLE_EQ(p[0], 0.475);
  EXPECT_DOUBLE_EQ(p[1], 0.475);
  EXPECT_DOUBLE_EQ(p[2], 0.025);
  EXPECT_EQ(learner.exploration_set_size(0), 4u);
  Rng rng(2718);
  int counts[4] = {0, 0, 0, 0};
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) ++counts[learner.explore(0, rng)];
  EXPECT_NEAR(counts[0] / double(kDraws), 0.475, 0.006);
  EXPECT_NEAR(counts[1] / double(kDraws), 0.475, 0.006);
  EXPECT_NEAR(counts[2] / double(kDraws), 0.025, 0.002);
  EXPECT_NEAR(counts[3] / double(kDraws), 0.025, 0.002);
}

TEST(QLearner, GreedyBreaksTiesUniformlyAndNeverExplores) {
  QLearner learner(1, 4, LearnerParams{}, Algorithm::Greedy);
  set_q(learner.tables(), 0, {1.0, 1.0, 0.0, 1.0});
  Rng rng(31);
  int counts[4] = {0, 0, 0, 0};
  constexpr int kDraws = 90000;
  for (int i = 0; i < kDraws; ++i) ++counts[learner.explore(0, rng)];
  EXPECT_EQ(counts[2], 0);
  for (int a : {0, 1, 3}) EXPECT_NEAR(counts[a] / double(kDraws), 1.0 / 3.0, 0.006) << "action " << a;
  EXPECT_EQ(learner.exploration_set_size(0), 3u);
  // A unique maximum needs no draw.
  set_q(learner.tables(), 0, {0.0, 2.0, 0.0, 1.0});
  const Rng before = rng;
  EXPECT_EQ(learner.test_action(0, rng), 1u);
  EXPECT_EQ(rng, before);
}

TEST(QLearner, BoltzmannUsesTheFixedTemperature) {
  QLearner learner(1, 2, LearnerParams{}, Algorithm::Boltzmann);  // tau 0.1
  learner.tables().q(0, 1) = 0.1 * std::log(3.0);                // weights 1 : 3
  const ActionValues p = learner.behaviour_probabilities(0);
  EXPECT_NEAR(p[0], 0.25, 1e-15);
  EXPECT_NEAR(p[1], 0.75, 1e-15);
}

TEST(QLearner, TestTrialsAreGreedy) {
  QLearner learner(1, 4, LearnerParams{}, Algorithm::Softmax);
  set_q(learner.tables(), 0, {0.1, 0.3, 0.2, -1.0});
  Rng rng(3);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(learner.test_action(0, rng), 1u);
}

TEST(QLearner, OnlyQLearningExplorationsAreAccepted) {
  EXPECT_THROW(QLearner(4, 4, LearnerParams{}, Algorithm::Satisficing), std::invalid_argument);
  EXPECT_THROW(QLearner(4, 4, LearnerParams{}, Algorithm::NormalizedSoftmax), std::invalid_argument);
  EXPECT_EQ(QLearner(4, 4, LearnerParams{}, Algorithm::EpsilonGreedy).exploration(), Algorithm::EpsilonGreedy);
}

}  // namespace
}  // namespace satsim::learner
