#pragma once
// A population of synthetic drivers whose parameters are drawn, seeded, from ranges. The
// paper tested 12 subjects after training with one driver; the default population is
// that trainer (index 0) plus 12 test drivers. Driver i's draws come from its own stream
// derive_named_seed(root, "driver", i), so adding drivers never changes earlier ones.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/car/distraction.h"
#include "sim/car/driver_synthetic.h"

namespace satsim::car {

struct UniformRange {
  double lo = 0.0;
  double hi = 0.0;   // draws are uniform on [lo, hi); lo == hi fixes the value
};

// Ranges around the defaults, wide enough to span cautious to assertive car following
// (a, b and s0 are Treiber & Kesting's calibrated IDM ranges: a 0.8-1.5, b 1.2-2, s0 1.5-3 m;
// T is drawn from 1.0-2.2 s, their 1-2 s widened at the cautious end).
struct PopulationParams {
  int count = 13;                                 // trainer + 12 subjects
  UniformRange max_accel_mps2 = {0.8, 1.5};
  UniformRange comfort_decel_mps2 = {1.2, 2.0};
  UniformRange min_gap_m = {1.5, 3.0};
  UniformRange time_headway_s = {1.0, 2.2};
  UniformRange desired_speed_mps = {27.0, 36.0};
  UniformRange reaction_delay_s = {0.7, 1.3};
  UniformRange gap_noise_rel_sd = {0.02, 0.08};
  UniformRange closing_speed_noise_sd_mps = {0.1, 0.5};
  UniformRange foot_transfer_s = {0.35, 0.6};
  UniformRange eyes_off_median_s = {0.9, 1.4};
  // Foot mode shares: give way, relax, resist.
  double give_way_share = 0.25;
  double resist_share = 0.25;
};

struct DriverProfile {
  int index = 0;
  std::uint64_t seed = 0;            // the driver's own stream (noise and glances derive from it)
  SyntheticDriverParams driver;
  DistractionParams distraction;
};

// Draws params.count drivers. `base` supplies everything not drawn (IDM delta, noise
// correlation, foot admittances, ...); `distraction` the glance model apart from its median.
std::vector<DriverProfile> draw_population(const PopulationParams& params, std::uint64_t root_seed,
                                           const SyntheticDriverParams& base = {},
                                           const DistractionParams& distraction = {});

// CSV of every drawn parameter, one driver a row (the record of who drove).
std::string population_csv(const std::vector<DriverProfile>& drivers);

// Throws std::invalid_argument when a range has lo > hi or the shares do not fit in [0, 1].
void check_population_params(const PopulationParams& p);

}  // namespace satsim::car
