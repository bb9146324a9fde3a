#include "sim/car/driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace satsim::car {

void check_foot_admittance(const FootAdmittance& foot, const std::string& field) {
  if (!(std::isfinite(foot.stiffness_Npm) && foot.stiffness_Npm > 0.0 && foot.stiffness_Npm <= 1e5))
    throw std::invalid_argument(field + ".stiffness_Npm is out of range");
  if (!(std::isfinite(foot.damping_Nspm) && foot.damping_Nspm >= 0.0 && foot.damping_Nspm <= 1e4))
    throw std::invalid_argument(field + ".damping_Nspm is out of range");
}

FootCommand foot_on_gas(const PedalParams& pedal, const FootAdmittance& foot, double position) {
  const double target = std::clamp(position, 0.0, 1.0);
  return {target, pedal_spring_force_N(pedal, target), foot.stiffness_Npm, foot.damping_Nspm};
}

double throttle_for_accel(const VehicleParams& v, double accel_mps2, double speed_mps) {
  const double needed_N = v.mass_kg * accel_mps2 + resistance_force_N(v, std::max(0.0, speed_mps));
  if (needed_N <= 0.0) return 0.0;
  const double full_N = engine_force_N(v.powertrain, 1.0, speed_mps);
  if (full_N <= needed_N) return 1.0;
  double u = needed_N / full_N;
  const double tolerance_N = 1e-6 * full_N;
  if (std::abs(engine_force_N(v.powertrain, u, speed_mps) - needed_N) <= tolerance_N) return u;
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    u = 0.5 * (lo + hi);
    (engine_force_N(v.powertrain, u, speed_mps) < needed_N ? lo : hi) = u;
  }
  return 0.5 * (lo + hi);
}

double brake_for_accel(const VehicleParams& v, double accel_mps2, double speed_mps) {
  const double beyond_coast = -accel_mps2 - engine_braking_decel_mps2(v, std::max(0.0, speed_mps));
  return std::clamp(beyond_coast / v.powertrain.max_brake_decel_mps2, 0.0, 1.0);
}

void FootPlacement::decide(double wanted_accel_mps2, double coast_decel_mps2) {
  if (where_ == Where::Gas && wanted_accel_mps2 < -coast_decel_mps2 - margin_mps2_) {
    where_ = Where::ToBrake;
    transfer_left_s_ = transfer_s_;
  } else if (where_ == Where::Brake && wanted_accel_mps2 > -coast_decel_mps2 + margin_mps2_) {
    where_ = Where::ToGas;
    transfer_left_s_ = transfer_s_;
  }
}

void FootPlacement::advance(double dt_s) {
  if (where_ != Where::ToBrake && where_ != Where::ToGas) return;
  transfer_left_s_ -= dt_s;
  // Half a step of tolerance so a transfer of k * dt takes exactly k steps.
  if (transfer_left_s_ <= 0.5 * dt_s) where_ = where_ == Where::ToBrake ? Where::Brake : Where::Gas;
}

DriverOutput pedal_commands(const VehicleParams& vehicle, const PedalParams& pedal,
                            const FootAdmittance& foot, FootPlacement::Where where,
                            double wanted_accel_mps2, double speed_mps) {
  DriverOutput out;
  out.wanted_accel_mps2 = wanted_accel_mps2;
  out.foot_on_gas = where == FootPlacement::Where::Gas;
  if (out.foot_on_gas) {
    out.foot = foot_on_gas(pedal, foot, throttle_for_accel(vehicle, wanted_accel_mps2, speed_mps));
  } else if (where == FootPlacement::Where::Brake) {
    out.brake = brake_for_accel(vehicle, wanted_accel_mps2, speed_mps);
  }
  return out;
}

}  // namespace satsim::car
