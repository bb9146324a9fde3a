#include "render/axis_ticks.h"

#include <gtest/gtest.h>

namespace satsim::render {
namespace {

TEST(AxisTicks, StepsAreOneTwoFiveAndLabelsHaveNoMinusZero) {
  EXPECT_DOUBLE_EQ(nice_step(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(1.0, 4), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(0.03, 3), 0.01);
  const std::vector<double> ticks = tick_values(-0.2, 0.4, 0.2);
  ASSERT_EQ(ticks.size(), 4u);
  EXPECT_EQ(ticks[1], 0.0);
  EXPECT_EQ(tick_label(ticks[2], 0.2), "0.2");
  EXPECT_EQ(tick_label(0.05, 0.05), "0.05");
  EXPECT_EQ(tick_label(2000, 2000), "2000");
  EXPECT_EQ(tick_label(-1e-17, 0.5), "0.0");
  EXPECT_EQ(tick_values(0, 10000, 2000).size(), 6u);
}

TEST(AxisTicks, TicksAreWholeMultiplesOfTheStepInsideTheRange) {
  // 0.1 .. 0.95 at 0.2: the multiples 0.2, 0.4, 0.6, 0.8 (0 and 1 lie outside).
  const std::vector<double> t = tick_values(0.1, 0.95, 0.2);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0.2);
  EXPECT_DOUBLE_EQ(t.back(), 0.8);
  // Both ends count when they are multiples, up to rounding: 0.3 / 0.1 is 2.9999999999999996.
  EXPECT_EQ(tick_values(0.3, 0.6, 0.1).size(), 4u);
  // A long axis counts multiples, so the last tick is k step, not a sum that drifted.
  EXPECT_EQ(tick_values(0, 1000, 0.1).back(), 1000.0);
  // Nothing for a step that is not positive or a range upside down.
  EXPECT_TRUE(tick_values(0, 1, 0).empty());
  EXPECT_TRUE(tick_values(1, 0, 0.5).empty());
  EXPECT_TRUE(tick_values(0, 1, -1).empty());
}

TEST(AxisTicks, StepAimsAtTheTargetCountFromAbove) {
  // 7 / 5 = 1.4 rounds up to 2 (fewer than 5 intervals, never more); 0.6 / 3 = 0.2 exactly.
  EXPECT_DOUBLE_EQ(nice_step(7.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(0.6, 3), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(301.0, 1), 500.0);
  EXPECT_DOUBLE_EQ(nice_step(12.0, 0), 20.0);  // a target of 0 counts as 1
  EXPECT_EQ(tick_label(-2.5, 0.5), "-2.5");
  EXPECT_EQ(tick_label(1234.4, 200), "1234");
}

}  // namespace
}  // namespace satsim::render
