#include "runner/following/metrics.h"

#include <algorithm>

namespace satsim::runner {

void MetricsAccumulator::add(const car::StepRecord& r, const car::ComfortMeasures& c) {
  ++steps_;
  danger_ += r.headway_s < danger_headway_s_ ? 1u : 0u;
  collisions_ += r.collision != 0 ? 1u : 0u;
  workload_high_ += c.workload_low ? 0u : 1u;
  haptic_on_ += r.action != 0 ? 1u : 0u;
  rewarded_ += r.reward > 0.0 ? 1u : 0u;
  effort_sum_ += c.effort_N;
  reversal_sum_ += c.reversal_rate_per_s;
  impedance_sum_ += c.impedance_N;
  headway_sum_ += r.headway_s;
  min_gap_m_ = std::min(min_gap_m_, r.gap_m);
}

SegmentMetrics MetricsAccumulator::finish(double dt_s) const {
  SegmentMetrics m;
  m.steps = steps_;
  m.duration_s = static_cast<double>(steps_) * dt_s;
  m.danger_steps = danger_;
  m.collisions = collisions_;
  if (steps_ == 0) return m;
  const double n = static_cast<double>(steps_);
  m.danger_fraction = static_cast<double>(danger_) / n;
  m.workload_effort_N = effort_sum_ / n;
  m.reversal_rate_per_s = reversal_sum_ / n;
  m.workload_high_fraction = static_cast<double>(workload_high_) / n;
  m.impedance_N = impedance_sum_ / n;
  m.haptic_on_fraction = static_cast<double>(haptic_on_) / n;
  m.reward_fraction = static_cast<double>(rewarded_) / n;
  m.mean_headway_s = headway_sum_ / n;
  m.min_gap_m = min_gap_m_;
  return m;
}

}  // namespace satsim::runner
