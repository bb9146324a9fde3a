#include "sim/car/pedal.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace satsim::car {

double pedal_spring_force_N(const PedalParams& p, double position) {
  return p.spring_preload_N + p.spring_stiffness_Npm * p.travel_m * position;
}

double pedal_haptic_force_N(const PedalParams& p, int action) {
  if (action < 0 || action >= static_cast<int>(p.haptic_forces_N.size())) {
    throw std::out_of_range("haptic action " + std::to_string(action) + " is not 0, 1 or 2");
  }
  return p.haptic_forces_N[static_cast<std::size_t>(action)];
}

double foot_force_N(const PedalParams& p, const FootCommand& foot, const PedalState& s) {
  const double force = foot.feedforward_N +
                       foot.stiffness_Npm * p.travel_m * (foot.target_position - s.position) -
                       foot.damping_Nspm * p.travel_m * s.velocity_per_s;
  return std::max(0.0, force);
}

PedalStepResult pedal_step(const PedalParams& p, PedalState& s, const FootCommand& foot,
                           double haptic_force_N, double dt_s) {
  const int n = std::max(1, p.substeps);
  const double h = dt_s / n;
  // Damping of pedal and foot, in position units: c / (m) per second.
  const double damping_per_s = (p.damping_Nspm + foot.damping_Nspm) / p.moving_mass_kg;
  double foot_sum_N = 0.0;
  for (int i = 0; i < n; ++i) {
    // The foot's damping is folded into the implicit term; its force is evaluated
    // without it here and reported with it.
    const double foot_N = std::max(
        0.0, foot.feedforward_N + foot.stiffness_Npm * p.travel_m * (foot.target_position - s.position));
    const double net_N = foot_N - pedal_spring_force_N(p, s.position) - haptic_force_N;
    const double accel_per_s2 = net_N / (p.moving_mass_kg * p.travel_m);
    s.velocity_per_s = (s.velocity_per_s + h * accel_per_s2) / (1.0 + h * damping_per_s);
    s.position += h * s.velocity_per_s;
    if (s.position <= 0.0) {
      s.position = 0.0;
      s.velocity_per_s = std::max(0.0, s.velocity_per_s);
    } else if (s.position >= 1.0) {
      s.position = 1.0;
      s.velocity_per_s = std::min(0.0, s.velocity_per_s);
    }
    foot_sum_N += foot_force_N(p, foot, s);
  }
  return {foot_sum_N / n, haptic_force_N};
}

void check_pedal_params(const PedalParams& p) {
  auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("pedal.") + field + " is out of range");
  };
  require(p.travel_m > 0.0, "travel_m");
  require(p.moving_mass_kg > 0.0, "moving_mass_kg");
  require(p.spring_preload_N >= 0.0, "spring_preload_N");
  require(p.spring_stiffness_Npm >= 0.0, "spring_stiffness_Npm");
  require(p.damping_Nspm >= 0.0, "damping_Nspm");
  for (double f : p.haptic_forces_N) require(f >= 0.0, "haptic_forces_N");
  require(p.substeps >= 1 && p.substeps <= 64, "substeps");
}

}  // namespace satsim::car
