#include "sim/car/lead_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/car/powertrain.h"

namespace satsim::car {
namespace {

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument(field + ": must be " + rule);
}

}  // namespace

void validate(const LeadControllerParams& p, const std::string& prefix) {
  require(std::isfinite(p.kp_per_s) && p.kp_per_s > 0.0 && p.kp_per_s <= 20.0, prefix + "kp_per_s", "in (0, 20]");
  require(std::isfinite(p.ki_per_s2) && p.ki_per_s2 >= 0.0 && p.ki_per_s2 <= 20.0, prefix + "ki_per_s2",
          "in [0, 20]");
  require(std::isfinite(p.integral_limit_mps) && p.integral_limit_mps >= 0.0, prefix + "integral_limit_mps",
          ">= 0");
  require(std::isfinite(p.hold_speed_mps) && p.hold_speed_mps >= 0.0 && p.hold_speed_mps <= 2.0,
          prefix + "hold_speed_mps", "in [0, 2]");
  require(std::isfinite(p.hold_brake) && p.hold_brake > 0.0 && p.hold_brake <= 1.0, prefix + "hold_brake",
          "in (0, 1]");
}

LeadController::LeadController(const LeadControllerParams& params, const VehicleParams& lead, double dt_s)
    : params_(params), vehicle_(lead), dt_s_(dt_s) {
  validate(params_);
  validate(vehicle_, "lead.");
  require(std::isfinite(dt_s) && dt_s > 0.0, "lead.controller.dt_s", "> 0");
}

VehicleControls LeadController::control(const LeadProfile& profile, double time_s, const VehicleState& lead) {
  const double v = lead.speed_mps;
  const double v_target = profile.target_speed_mps(time_s);
  const double a_target = profile.target_accel_mps2(time_s);

  // Standstill wanted and reached: hold the brake instead of hunting around 0 m/s.
  if (v_target <= 1e-3 && a_target <= 0.0 && v < params_.hold_speed_mps) {
    integral_mps_ = 0.0;
    return {0.0, params_.hold_brake};
  }

  const double error = v_target - v;
  const double a_demand = a_target + params_.kp_per_s * error + params_.ki_per_s2 * integral_mps_;
  // Net force the powertrain must supply: inertia of the demand plus what drag and rolling take.
  const double force_N = vehicle_.mass_kg * a_demand + resistance_force_N(vehicle_, std::max(0.0, v));

  VehicleControls out;
  bool saturated = false;
  if (force_N >= 0.0) {
    const double full_N = engine_force_N(vehicle_.powertrain, 1.0, v);
    out.throttle = full_N > 0.0 ? std::min(1.0, force_N / full_N) : 1.0;
    saturated = force_N >= full_N;
  } else {
    const double full_decel = vehicle_.powertrain.max_brake_decel_mps2;
    const double decel = -force_N / vehicle_.mass_kg;
    out.brake = std::min(1.0, decel / full_decel);
    saturated = decel >= full_decel;
  }
  // Conditional integration: while the actuator saturates, only let the integrator unwind.
  const bool winds_up = saturated && ((force_N >= 0.0) == (error > 0.0));
  if (!winds_up) {
    integral_mps_ = std::clamp(integral_mps_ + error * dt_s_, -params_.integral_limit_mps,
                               params_.integral_limit_mps);
  }
  return out;
}

}  // namespace satsim::car
