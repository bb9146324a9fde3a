#include "learner/learner_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace satsim::learner {
namespace {

TEST(AlphaSchedule, PaperDecayAtHandComputedEpochs) {
  const AlphaSchedule alpha;  // PaperDecay
  // i = 0: max{1/2, 0.25/(1+e^-5) = 0.2483} = 0.5
  EXPECT_DOUBLE_EQ(alpha.at(0), 0.5);
  // i = 1: max{1/3, 0.25/(1+e^-4.9995) = 0.2483} = 1/3
  EXPECT_DOUBLE_EQ(alpha.at(1), 1.0 / 3.0);
  // i = 10000: max{1/10002, 0.25/(1+e^0) = 0.125} = 0.125
  EXPECT_DOUBLE_EQ(alpha.at(10000), 0.125);
  // i = 20000: max{1/20002 = 4.9995e-5, 0.25/(1+e^5) = 0.25/149.41316 = 0.00167321}
  EXPECT_NEAR(alpha.at(20000), 0.0016732127310712139, 1e-17);
  // i = 100000: the sigmoid is ~0.25 e^-45, so the 1/(i+2) branch rules.
  EXPECT_DOUBLE_EQ(alpha.at(100000), 1.0 / 100002.0);
  // Huge epochs: exp overflows to inf, the sigmoid is 0, alpha stays 1/(i+2) > 0.
  EXPECT_GT(alpha.at(10'000'000'000ull), 0.0);
}

TEST(AlphaSchedule, ConstantIgnoresTheEpoch) {
  AlphaSchedule alpha;
  alpha.kind = AlphaSchedule::Kind::Constant;
  EXPECT_EQ(alpha.at(0), 0.1);
  EXPECT_EQ(alpha.at(123456), 0.1);
}

TEST(TrembleScale, ClosedFormHTimesDecayToTheEpoch) {
  const LearnerParams p;  // H = 0.001, decay 0.999
  EXPECT_DOUBLE_EQ(tremble_scale(p, 0), 0.001);
  // 0.001 * 0.999^1000 = 0.001 * 0.36769542477 = 3.6769542477e-4
  EXPECT_NEAR(tremble_scale(p, 1000), 3.6769542477096376e-4, 1e-18);
  // 0.001 * 0.999^100000 = 3.5385e-47: small but a normal number.
  EXPECT_NEAR(tremble_scale(p, 100000) / 3.5385276883431276e-47, 1.0, 1e-9);
  EXPECT_EQ(std::fpclassify(tremble_scale(p, 100000)), FP_NORMAL);
}

TEST(TrembleScale, FlushesToZeroInsteadOfGoingSubnormal) {
  const LearnerParams p;
  // 0.001 * 0.999^570000 = 2.1e-251 < 1e-250: flushed. Never subnormal at any epoch.
  EXPECT_EQ(tremble_scale(p, 570000), 0.0);
  for (std::uint64_t t = 0; t < 2'000'000; t += 997) {
    const int c = std::fpclassify(tremble_scale(p, t));
    EXPECT_TRUE(c == FP_NORMAL || c == FP_ZERO) << "epoch " << t;
  }
}

TEST(LearnerParams, DefaultsAreThePapers) {
  const LearnerParams p;
  EXPECT_EQ(p.gamma, 0.95);
  EXPECT_EQ(p.alpha.kind, AlphaSchedule::Kind::PaperDecay);
  EXPECT_EQ(p.tremble_H, 0.001);
  EXPECT_EQ(p.tremble_decay, 0.999);
  EXPECT_EQ(p.caution_q, 1.0);
  EXPECT_EQ(p.greedy_probability, 0.925);
  EXPECT_EQ(p.initial_value, 1.0);
  EXPECT_FALSE(check_params(p).has_value());
}

TEST(LearnerParams, OutOfRangeFieldsAreNamed) {
  LearnerParams p;
  p.gamma = 1.5;
  ASSERT_TRUE(check_params(p).has_value());
  EXPECT_EQ(check_params(p)->key, "gamma");
  EXPECT_EQ(check_params(p)->message, "must be in [0, 1]");
  try {
    require_valid(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "learner params: gamma: must be in [0, 1]");
  }

  LearnerParams q;
  q.tremble_decay = 0.0;
  EXPECT_EQ(check_params(q)->key, "tremble_decay");
  q = {};
  q.temperature = -1.0;
  EXPECT_EQ(check_params(q)->key, "temperature");
  q = {};
  q.epsilon = std::nan("");
  EXPECT_EQ(check_params(q)->key, "epsilon");
  q = {};
  q.alpha.kind = AlphaSchedule::Kind::Constant;
  q.alpha.constant_alpha = 0.0;
  EXPECT_EQ(check_params(q)->key, "alpha_constant");
}

}  // namespace
}  // namespace satsim::learner
