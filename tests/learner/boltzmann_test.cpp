#include "learner/boltzmann.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace satsim::learner {
namespace {

using Row = std::vector<double>;

TEST(Boltzmann, FixedTemperatureProbabilities) {
  // Values 0 and 0.1 ln 2 at tau = 0.1: weights 1 and 2 -> 1/3, 2/3.
  const ActionValues p = boltzmann_probabilities(Row{0.0, 0.1 * std::log(2.0)}, 0.1);
  EXPECT_NEAR(p[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(p[1], 2.0 / 3.0, 1e-15);
  EXPECT_EQ(p[2], 0.0);
}

TEST(GreedySoftmax, OneNonGreedyActionHasAClosedForm) {
  // Values (1, 0): exp(-beta) = 0.075 / 0.925 -> beta = ln(0.925 / 0.075) = 2.5123056...
  EXPECT_NEAR(GreedySoftmax(0.925).inverse_temperature(Row{1.0, 0.0}), 2.512305623976115, 1e-12);
}

TEST(GreedySoftmax, GreedyActionGetsExactlyTheGreedyProbability) {
  // Q row (1, 0.5, 0.2, 0): gaps 0.5, 0.8, 1.0; beta = 5.4828873 solves
  // e^-0.5b + e^-0.8b + e^-b = 0.075/0.925. Probabilities from an independent bisection:
  const ActionValues p = GreedySoftmax(0.925).probabilities(Row{1.0, 0.5, 0.2, 0.0});
  EXPECT_NEAR(p[0], 0.925, 1e-12);
  EXPECT_NEAR(p[1], 0.059641407719011545, 1e-12);
  EXPECT_NEAR(p[2], 0.011513081454279959, 1e-12);
  EXPECT_NEAR(p[3], 0.0038455108267085075, 1e-12);
  EXPECT_NEAR(GreedySoftmax(0.925).inverse_temperature(Row{1.0, 0.5, 0.2, 0.0}), 5.482887288578583, 1e-9);
}

TEST(GreedySoftmax, TiesAtTheMaximumShareTheGreedyProbability) {
  const ActionValues p = GreedySoftmax(0.925).probabilities(Row{1.0, 0.0, 1.0, 0.0});
  EXPECT_NEAR(p[0], 0.4625, 1e-12);
  EXPECT_NEAR(p[2], 0.4625, 1e-12);
  EXPECT_NEAR(p[1], 0.0375, 1e-12);
  EXPECT_NEAR(p[3], 0.0375, 1e-12);
}

TEST(GreedySoftmax, UniformWhenTheTargetIsUnreachableAndGreedyWhenPIsOne) {
  const ActionValues all_equal = GreedySoftmax(0.925).probabilities(Row{0.5, 0.5, 0.5, 0.5});
  for (int a = 0; a < 4; ++a) EXPECT_EQ(all_equal[a], 0.25);
  // Three of four greedy: 3/4 already exceeds 0.7, so no temperature gives 0.7 -> uniform.
  const ActionValues unreachable = GreedySoftmax(0.7).probabilities(Row{1.0, 1.0, 1.0, 0.0});
  for (int a = 0; a < 4; ++a) EXPECT_EQ(unreachable[a], 0.25);
  const ActionValues greedy = GreedySoftmax(1.0).probabilities(Row{1.0, 0.0, 1.0});
  EXPECT_EQ(greedy[0], 0.5);
  EXPECT_EQ(greedy[1], 0.0);
  EXPECT_EQ(greedy[2], 0.5);
}

TEST(GreedySoftmax, HugeAndTinyGapsStillConverge) {
  for (double scale : {1e-9, 1e-3, 1.0, 1e3, 1e6}) {
    const ActionValues p = GreedySoftmax(0.925).probabilities(Row{scale, 0.0, -0.5 * scale, -2.0 * scale});
    EXPECT_NEAR(p[0], 0.925, 1e-12) << "scale " << scale;
    EXPECT_NEAR(p[0] + p[1] + p[2] + p[3], 1.0, 1e-12);
  }
}

TEST(Sampling, SampledFrequenciesMatchTheProbabilitiesWithOneDrawEach) {
  const Row q{1.0, 0.5, 0.2, 0.0};
  Rng rng(2024);
  int counts[4] = {0, 0, 0, 0};
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    Rng before = rng;
    ++counts[GreedySoftmax(0.925).sample(q, rng)];
    before.uniform01();
    ASSERT_EQ(rng, before);  // exactly one uniform01 per sample
  }
  const ActionValues p = GreedySoftmax(0.925).probabilities(q);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(counts[a] / double(kDraws), p[a], 0.003) << "action " << a;

  int boltz[2] = {0, 0};
  for (int i = 0; i < kDraws; ++i) ++boltz[sample_boltzmann(Row{0.0, 0.1 * std::log(2.0)}, 0.1, rng)];
  EXPECT_NEAR(boltz[1] / double(kDraws), 2.0 / 3.0, 0.004);
}

// The two shortcuts of the sampling path: one non-greedy action needs no temperature, and
// a gap so wide that its weight underflows is never drawn; both must match probabilities().
TEST(Sampling, OneNonGreedyActionAndAnUnderflowingGapMatchTheProbabilities) {
  const GreedySoftmax softmax(0.925);
  Rng rng(7);
  constexpr int kDraws = 200000;
  int one_other[4] = {0, 0, 0, 0};
  for (int i = 0; i < kDraws; ++i) ++one_other[softmax.sample(Row{1.0, 1.0, 1.0, 0.0}, rng)];
  // Three greedy actions share 0.925 and the fourth gets the rest, 0.075.
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(one_other[a] / double(kDraws), 0.925 / 3.0, 0.003) << "action " << a;
  EXPECT_NEAR(one_other[3] / double(kDraws), 0.075, 0.002);

  // Gaps 1 and 1e6: the solve puts beta at log(0.925/0.075) = 2.51, so the far action's
  // weight exp(-2.59e6) is exactly 0 and action 1 takes the whole non-greedy share.
  const Row far{1.0, 0.0, -1e6 + 1.0, 1.0 - 2e6};
  const ActionValues p = softmax.probabilities(far);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(p[3], 0.0);
  EXPECT_NEAR(p[1], 0.075, 1e-12);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < kDraws; ++i) ++counts[softmax.sample(far, rng)];
  EXPECT_EQ(counts[2] + counts[3], 0);
  EXPECT_NEAR(counts[1] / double(kDraws), 0.075, 0.002);
}

TEST(Sampling, CountAtLeast) {
  const ActionValues p{0.5, 0.01, 0.0099, 0.4801};
  EXPECT_EQ(count_at_least(p, 4, 0.01), 3u);
}

}  // namespace
}  // namespace satsim::learner
