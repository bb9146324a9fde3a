// A segment's metrics (runner/following/metrics.h) from four hand-made steps, by hand.

#include <gtest/gtest.h>

#include "runner/following/metrics.h"

namespace satsim::runner {
namespace {

car::StepRecord step(double headway_s, double gap_m, int action, double reward, int collision) {
  car::StepRecord r;
  r.headway_s = headway_s;
  r.gap_m = gap_m;
  r.action = action;
  r.reward = reward;
  r.collision = collision;
  return r;
}

car::ComfortMeasures comfort(double effort_N, double reversal_per_s, double impedance_N, bool workload_low) {
  car::ComfortMeasures c;
  c.effort_N = effort_N;
  c.reversal_rate_per_s = reversal_per_s;
  c.impedance_N = impedance_N;
  c.workload_low = workload_low;
  return c;
}

TEST(SegmentMetrics, FourStepsByHand) {
  MetricsAccumulator acc(0.7);
  acc.add(step(2.0, 30.0, 0, 1.0, 0), comfort(1.0, 0.0, 0.0, true));
  acc.add(step(0.69, 12.0, 2, 0.0, 0), comfort(3.0, 0.5, 4.0, false));
  acc.add(step(0.7, 5.0, 1, 0.0, 1), comfort(2.0, 0.25, 2.0, false));  // 0.7 is not below 0.7
  acc.add(step(0.1, 0.0, 0, 1.0, 1), comfort(6.0, 0.25, 2.0, true));
  const SegmentMetrics m = acc.finish(0.01);
  EXPECT_EQ(m.steps, 4u);
  EXPECT_DOUBLE_EQ(m.duration_s, 0.04);
  EXPECT_EQ(m.danger_steps, 2u);                // 0.69 and 0.1
  EXPECT_DOUBLE_EQ(m.danger_fraction, 0.5);
  EXPECT_EQ(m.collisions, 2u);                  // steps, not crashes
  EXPECT_DOUBLE_EQ(m.workload_effort_N, 3.0);   // (1 + 3 + 2 + 6) / 4
  EXPECT_DOUBLE_EQ(m.reversal_rate_per_s, 0.25);
  EXPECT_DOUBLE_EQ(m.workload_high_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.impedance_N, 2.0);
  EXPECT_DOUBLE_EQ(m.haptic_on_fraction, 0.5);  // actions 2 and 1
  EXPECT_DOUBLE_EQ(m.reward_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.mean_headway_s, 0.8725);   // 3.49 / 4
  EXPECT_EQ(m.min_gap_m, 0.0);
}

TEST(SegmentMetrics, NoStepsLeaveEveryShareZero) {
  const SegmentMetrics m = MetricsAccumulator(0.7).finish(0.01);
  EXPECT_EQ(m.steps, 0u);
  EXPECT_EQ(m.duration_s, 0.0);
  EXPECT_EQ(m.danger_fraction, 0.0);
  EXPECT_EQ(m.mean_headway_s, 0.0);
}

}  // namespace
}  // namespace satsim::runner
