#include "core/numerical_error.h"

#include <gtest/gtest.h>

#include <limits>

namespace satsim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NumericalError, MessageIsWhereThenProblem) {
  NumericalError e("training, t = 312.467 s", "ego speed (ego_speed_mps) is nan");
  EXPECT_STREQ(e.what(), "training, t = 312.467 s: ego speed (ego_speed_mps) is nan");
  EXPECT_EQ(e.where(), "training, t = 312.467 s");
  EXPECT_EQ(e.problem(), "ego speed (ego_speed_mps) is nan");
}

TEST(NumericalError, WithinPrefixesTheOuterContext) {
  const NumericalError inner("epoch 17", "table Q at state 12, action 3 is inf");
  EXPECT_STREQ(inner.within("greedy, world 0, learner 3").what(),
               "greedy, world 0, learner 3, epoch 17: table Q at state 12, action 3 is inf");
  EXPECT_STREQ(NumericalError("", "x is nan").within("outer").what(), "outer: x is nan");
  EXPECT_STREQ(NumericalError("", "x is nan").what(), "x is nan");
}

TEST(NumericalError, ValueTextNamesNonFiniteValuesWithoutSign) {
  EXPECT_EQ(value_text(kNan), "nan");
  EXPECT_EQ(value_text(-kNan), "nan");
  EXPECT_EQ(value_text(kInf), "inf");
  EXPECT_EQ(value_text(-kInf), "-inf");
  EXPECT_EQ(value_text(0.1), "0.10000000000000001");  // round-trips
}

TEST(NumericalError, TimeTextIsMilliseconds) {
  EXPECT_EQ(time_text(312.4666), "t = 312.467 s");
  EXPECT_EQ(time_text(0.25), "t = 0.250 s");
}

}  // namespace
}  // namespace satsim
