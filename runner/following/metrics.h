#pragma once
// What one car-following segment measured (Section 5.2): the share of time in "imminent
// danger" (time headway below a threshold, 0.7 s in the paper), collisions, the comfort
// measures behind the reward, and how often the haptic force was on. Accumulated step by
// step in O(1) without storing the steps.

#include <cstdint>

#include "sim/car/comfort.h"
#include "sim/car/step_record.h"

namespace satsim::runner {

struct SegmentMetrics {
  std::uint64_t steps = 0;
  double duration_s = 0.0;
  double danger_fraction = 0.0;        // steps with headway_s < danger threshold / steps
  std::uint64_t danger_steps = 0;
  std::uint64_t collisions = 0;        // steps with chassis contact (one per crash with reset_gap)
  double workload_effort_N = 0.0;      // mean windowed effort (comfort.h), the workload figure
  double reversal_rate_per_s = 0.0;    // mean windowed pedal reversal rate
  double workload_high_fraction = 0.0; // share of steps whose workload was not low
  double impedance_N = 0.0;            // mean windowed impedance
  double haptic_on_fraction = 0.0;     // share of steps with a non-zero haptic action
  double reward_fraction = 0.0;        // share of steps with the comfort reinforcer (both low)
  double mean_headway_s = 0.0;
  double min_gap_m = 0.0;
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double danger_headway_s) : danger_headway_s_(danger_headway_s) {}
  void add(const car::StepRecord& r, const car::ComfortMeasures& c);
  SegmentMetrics finish(double dt_s) const;

 private:
  double danger_headway_s_;
  std::uint64_t steps_ = 0, danger_ = 0, collisions_ = 0, workload_high_ = 0, haptic_on_ = 0, rewarded_ = 0;
  double effort_sum_ = 0.0, reversal_sum_ = 0.0, impedance_sum_ = 0.0, headway_sum_ = 0.0;
  double min_gap_m_ = 1e300;
};

}  // namespace satsim::runner
