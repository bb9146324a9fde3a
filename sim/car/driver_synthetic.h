#pragma once
// A synthetic human driver: an IDM car-following intent seen through a perception-
// reaction delay and perception noise, turned into pedal commands through the powertrain,
// with a foot that moves between gas and brake and holds the gas pedal with a
// mode-dependent admittance (give way / relax / resist the haptic force).
//
// Each step: perceive (noisy sample of gap and closing speed, frozen while the eyes are
// off the road) -> delay line -> decide (IDM on the delayed sample, optionally extrapolated
// over the delay) -> pedal commands. While the eyes are off the foot holds its command.

#include <cstddef>
#include <vector>

#include "core/rng.h"
#include "sim/car/driver.h"
#include "sim/car/idm.h"

namespace satsim::car {

struct SyntheticDriverParams {
  IdmParams idm;
  // Perception-reaction delay: about 1 s for an expected event in car following
  // (Green 2000, "How long does it take to stop?"; Treiber's HDM uses 0.6-1.2 s).
  double reaction_delay_s = 1.0;
  // Extrapolate the delayed gap to now with the delayed lead speed and the driver's own
  // speed history (Treiber, Kesting & Helbing 2006, Human Driver Model).
  bool anticipate = true;
  // Perception errors: Ornstein-Uhlenbeck processes as in the HDM (relative gap error,
  // Weber fraction ~5 %, and closing-speed error) passed through a first-order low-pass
  // of noise_smoothing_s. A raw OU path is continuous but has white-noise increments,
  // which a stiff foot would turn into pedal jitter (several reversals a second); the
  // smoothed error has a continuous derivative. Its sd is sd * sqrt(tau / (tau + tau_f))
  // = 0.89 sd with the defaults.
  double gap_noise_rel_sd = 0.05;
  double closing_speed_noise_sd_mps = 0.3;
  double noise_correlation_s = 2.0;
  double noise_smoothing_s = 0.5;
  // Foot transfer from gas to brake (0.45 s, e.g. Olson & Sivak's movement times).
  double foot_transfer_s = 0.45;
  double brake_margin_mps2 = 0.15;   // hysteresis around coasting for pedal changes
  FootParams foot;
};

class SyntheticDriver {
 public:
  // Sizes the delay line for dt_s once; no allocation after construction.
  SyntheticDriver(const SyntheticDriverParams& params, const VehicleParams& vehicle,
                  const PedalParams& pedal, double dt_s);

  // One step. eyes_on = false freezes the visual input and holds the foot command.
  const DriverOutput& step(const DriverObservation& obs, bool eyes_on, Rng& rng);

  const DriverOutput& output() const { return out_; }
  const SyntheticDriverParams& params() const { return params_; }
  FootPlacement::Where foot_placement() const { return placement_.where(); }
  // Sets the foot's admittance mode (a scenario may switch it during an episode).
  void set_foot_mode(FootMode mode) { params_.foot.mode = mode; }

 private:
  struct Percept {
    double gap_m = 0.0;
    double lead_speed_mps = 0.0;
    double ego_speed_mps = 0.0;
  };
  Percept perceive(const DriverObservation& obs, Rng& rng);

  SyntheticDriverParams params_;
  VehicleParams vehicle_;
  PedalParams pedal_;
  double dt_s_;
  std::vector<Percept> delay_line_;  // ring buffer, delay steps + 1 long
  std::size_t head_ = 0;
  bool primed_ = false;
  Percept last_seen_;
  double gap_error_raw_ = 0.0;         // relative, OU state
  double closing_error_raw_mps_ = 0.0; // OU state
  double gap_error_ = 0.0;             // low-passed: what the driver's percept carries
  double closing_error_mps_ = 0.0;
  FootPlacement placement_;
  DriverOutput out_;
};

void check_synthetic_driver_params(const SyntheticDriverParams& p);

}  // namespace satsim::car
