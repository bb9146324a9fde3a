#include "sim/car/comfort.h"

#include <gtest/gtest.h>

namespace satsim::car {
namespace {

// Window of 1 s at dt 0.1 s: 10 samples.
ComfortParams one_second_window() {
  ComfortParams p;
  p.window_s = 1.0;
  return p;
}

TEST(Comfort, HoldingThePedalIsNoWorkload) {
  ComfortMonitor m(one_second_window(), 0.1);
  for (int i = 0; i < 20; ++i) m.update({30.0, 30.0, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(m.measures().effort_N, 0.0);
  EXPECT_DOUBLE_EQ(m.measures().reversal_rate_per_s, 0.0);
  EXPECT_TRUE(m.measures().comfortable());
}

TEST(Comfort, EffortBeyondTheSpringIsWindowed) {
  ComfortMonitor m(one_second_window(), 0.1);
  // 5 samples of 5 N beyond the spring then 5 of none: mean 2.5 N < 3 N (low).
  for (int i = 0; i < 5; ++i) m.update({35.0, 30.0, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(m.measures().effort_N, 5.0);  // window not yet full: mean of 5
  EXPECT_FALSE(m.measures().workload_low);
  for (int i = 0; i < 5; ++i) m.update({30.0, 30.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(m.measures().effort_N, 2.5, 1e-12);
  EXPECT_TRUE(m.measures().workload_low);
  // Five more quiet samples push the effortful ones out of the window.
  for (int i = 0; i < 5; ++i) m.update({30.0, 30.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(m.measures().effort_N, 0.0, 1e-12);
}

TEST(Comfort, PedalReversalRate) {
  ComfortMonitor m(one_second_window(), 0.1);
  // Velocity +,-,+,- ... for 10 samples: 9 reversals in 1 s.
  for (int i = 0; i < 10; ++i) m.update({30.0, 30.0, (i % 2 == 0) ? 0.2 : -0.2, 0.0, 0.0});
  EXPECT_NEAR(m.measures().reversal_rate_per_s, 9.0, 1e-12);
  EXPECT_FALSE(m.measures().workload_low);
  // Motion inside the 0.05 /s deadband sets no sign and counts no reversal.
  ComfortMonitor quiet(one_second_window(), 0.1);
  for (int i = 0; i < 10; ++i) quiet.update({30.0, 30.0, (i % 2 == 0) ? 0.04 : -0.04, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(quiet.measures().reversal_rate_per_s, 0.0);
  // One slow press and release: one reversal in 1 s, above 0.5 /s.
  ComfortMonitor once(one_second_window(), 0.1);
  for (int i = 0; i < 10; ++i) once.update({30.0, 30.0, i < 5 ? 0.3 : -0.3, 0.0, 0.0});
  EXPECT_NEAR(once.measures().reversal_rate_per_s, 1.0, 1e-12);
}

TEST(Comfort, ImpedanceCountsHapticForceAgainstAPressingFoot) {
  ComfortMonitor m(one_second_window(), 0.1);
  // 10 N haptic force throughout; the foot wants deeper (target - position = 0.05) in 4 of
  // 10 samples and is on target in the rest: impedance = 4 * 10 / 10 = 4 N (not low, > 2 N).
  for (int i = 0; i < 10; ++i) m.update({40.0, 30.0, 0.0, 10.0, i < 4 ? 0.05 : 0.0});
  EXPECT_NEAR(m.measures().impedance_N, 4.0, 1e-12);
  EXPECT_FALSE(m.measures().impedance_low);
  EXPECT_FALSE(m.measures().comfortable());
  // Haptic force while the foot eases off (target shallower) is no impedance.
  ComfortMonitor easing(one_second_window(), 0.1);
  for (int i = 0; i < 10; ++i) easing.update({30.0, 30.0, 0.0, 10.0, -0.05});
  EXPECT_DOUBLE_EQ(easing.measures().impedance_N, 0.0);
  EXPECT_TRUE(easing.measures().impedance_low);
}

TEST(Comfort, ParamsAreChecked) {
  ComfortParams p;
  p.window_s = 0.0;
  EXPECT_THROW(check_comfort_params(p), std::invalid_argument);
  EXPECT_NO_THROW(check_comfort_params(ComfortParams{}));
}

TEST(DecisionComfort, JudgesOnlyTheDecisionsOwnSteps) {
  ComfortParams p;  // effort < 3 N, reversals < 1 /s, impedance < 2 N
  ComfortMonitor m(p, 0.5);
  // Two steps pushing 10 N, then a new decision of two steps at 1 N: the window (2 s = 4
  // steps) still averages 5.5 N, the new decision alone 1 N.
  for (int i = 0; i < 2; ++i) m.update({30.0, 20.0, 0.0, 10.0, 0.0});
  DecisionComfort d;
  for (int i = 0; i < 2; ++i) {
    m.update({21.0, 20.0, 0.0, 0.0, 0.0});
    d.add(m.last_entry());
  }
  EXPECT_NEAR(m.measures().effort_N, 5.5, 1e-12);
  EXPECT_FALSE(m.measures().workload_low);
  const ComfortMeasures own = d.measures(p, 0.5);
  EXPECT_NEAR(own.effort_N, 1.0, 1e-12);
  EXPECT_TRUE(own.comfortable());
  EXPECT_TRUE(DecisionComfort{}.measures(p, 0.5).comfortable());  // no steps: nothing felt
}

}  // namespace
}  // namespace satsim::car
