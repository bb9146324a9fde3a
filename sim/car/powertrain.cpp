#include "sim/car/powertrain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/car/vehicle_params.h"

namespace satsim::car {
namespace {

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument(field + ": must be " + rule);
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

std::size_t gear_for_speed(const PowertrainParams& p, double speed_mps) {
  const double v = std::max(0.0, speed_mps);
  std::size_t best = 0;
  double best_err = std::abs(p.gear_ratios_radpm[0] * v - p.peak_omega_radps);
  for (std::size_t n = 1; n < p.gear_ratios_radpm.size(); ++n) {
    const double err = std::abs(p.gear_ratios_radpm[n] * v - p.peak_omega_radps);
    if (err < best_err) {
      best = n;
      best_err = err;
    }
  }
  return best;
}

double engine_torque_Nm(const PowertrainParams& p, double omega_radps) {
  const double r = omega_radps / p.peak_omega_radps - 1.0;
  return std::max(0.0, p.max_torque_Nm * (1.0 - p.beta * r * r));
}

double engine_force_N(const PowertrainParams& p, double throttle_0to1, double speed_mps) {
  const double u = std::clamp(throttle_0to1, 0.0, 1.0);
  const double v = std::max(0.0, speed_mps);
  const double alpha = p.gear_ratios_radpm[gear_for_speed(p, v)];
  return alpha * u * engine_torque_Nm(p, alpha * v);
}

double brake_decel_mps2(const PowertrainParams& p, double brake_0to1) {
  return std::clamp(brake_0to1, 0.0, 1.0) * p.max_brake_decel_mps2;
}

double drag_force_N(const VehicleParams& v, double speed_mps) {
  return 0.5 * v.air_density_kgpm3 * v.drag_coefficient * v.frontal_area_m2 * speed_mps * speed_mps *
         sign(speed_mps);
}

double rolling_resistance_N(const VehicleParams& v, double speed_mps) {
  return v.rolling_resistance * v.mass_kg * kGravity_mps2 * sign(speed_mps);
}

double resistance_force_N(const VehicleParams& v, double speed_mps) {
  return drag_force_N(v, speed_mps) + rolling_resistance_N(v, speed_mps);
}

double engine_braking_decel_mps2(const VehicleParams& v, double speed_mps) {
  return resistance_force_N(v, std::max(0.0, speed_mps)) / v.mass_kg;
}

void validate(const PowertrainParams& p, const std::string& prefix) {
  require(finite_positive(p.max_torque_Nm) && p.max_torque_Nm <= 5000.0, prefix + "max_torque_Nm",
          "in (0, 5000]");
  require(finite_positive(p.peak_omega_radps) && p.peak_omega_radps <= 2000.0, prefix + "peak_omega_radps",
          "in (0, 2000]");
  require(std::isfinite(p.beta) && p.beta >= 0.0 && p.beta < 1.0, prefix + "beta", "in [0, 1)");
  for (std::size_t n = 0; n < p.gear_ratios_radpm.size(); ++n) {
    const std::string field = prefix + "gear_ratios_radpm[" + std::to_string(n) + "]";
    require(finite_positive(p.gear_ratios_radpm[n]) && p.gear_ratios_radpm[n] <= 500.0, field, "in (0, 500]");
    if (n > 0) require(p.gear_ratios_radpm[n] < p.gear_ratios_radpm[n - 1], field, "below the previous gear's");
  }
  require(finite_positive(p.max_brake_decel_mps2) && p.max_brake_decel_mps2 <= 12.0,
          prefix + "max_brake_decel_mps2", "in (0, 12]");
}

// VehicleParams has no .cpp of its own; its check lives with the formulas that use it.
void validate(const VehicleParams& v, const std::string& prefix) {
  require(finite_positive(v.mass_kg) && v.mass_kg >= 100.0 && v.mass_kg <= 40000.0, prefix + "mass_kg",
          "in [100, 40000]");
  require(std::isfinite(v.drag_coefficient) && v.drag_coefficient >= 0.0 && v.drag_coefficient <= 2.0,
          prefix + "drag_coefficient", "in [0, 2]");
  require(finite_positive(v.frontal_area_m2) && v.frontal_area_m2 <= 20.0, prefix + "frontal_area_m2",
          "in (0, 20]");
  require(std::isfinite(v.rolling_resistance) && v.rolling_resistance >= 0.0 && v.rolling_resistance <= 0.1,
          prefix + "rolling_resistance", "in [0, 0.1]");
  require(std::isfinite(v.air_density_kgpm3) && v.air_density_kgpm3 >= 0.0 && v.air_density_kgpm3 <= 2.0,
          prefix + "air_density_kgpm3", "in [0, 2]");
  require(finite_positive(v.length_m) && v.length_m >= 1.0 && v.length_m <= 25.0, prefix + "length_m",
          "in [1, 25]");
  require(finite_positive(v.width_m) && v.width_m >= 0.5 && v.width_m <= 4.0, prefix + "width_m", "in [0.5, 4]");
  require(finite_positive(v.body_height_m) && v.body_height_m <= 5.0, prefix + "body_height_m", "in (0, 5]");
  require(std::isfinite(v.ground_clearance_m) && v.ground_clearance_m > 0.0 && v.ground_clearance_m < v.com_height_m,
          prefix + "ground_clearance_m", "in (0, com_height_m)");
  require(finite_positive(v.com_height_m) && v.com_height_m < v.ground_clearance_m + v.body_height_m,
          prefix + "com_height_m", "inside the body box");
  require(finite_positive(v.wheelbase_m) && v.wheelbase_m < v.length_m, prefix + "wheelbase_m",
          "in (0, length_m)");
  require(finite_positive(v.track_m) && v.track_m <= v.width_m, prefix + "track_m", "in (0, width_m]");
  require(finite_positive(v.wheel_radius_m) && v.wheel_radius_m <= 1.0, prefix + "wheel_radius_m", "in (0, 1]");
  require(finite_positive(v.suspension_rest_m) && v.suspension_rest_m <= 1.0, prefix + "suspension_rest_m",
          "in (0, 1]");
  // The static compression g / (4 k) must leave the spring some length at rest.
  require(finite_positive(v.suspension_stiffness) && kGravity_mps2 / (4.0 * v.suspension_stiffness) <
                                                         0.8 * v.suspension_rest_m,
          prefix + "suspension_stiffness", "high enough that the static sag g/(4k) < 0.8 * suspension_rest_m");
  require(std::isfinite(v.damping_compression) && v.damping_compression >= 0.0 && v.damping_compression <= 50.0,
          prefix + "damping_compression", "in [0, 50]");
  require(std::isfinite(v.damping_relaxation) && v.damping_relaxation >= 0.0 && v.damping_relaxation <= 50.0,
          prefix + "damping_relaxation", "in [0, 50]");
  require(finite_positive(v.max_suspension_travel_m) && v.max_suspension_travel_m <= v.suspension_rest_m,
          prefix + "max_suspension_travel_m", "in (0, suspension_rest_m]");
  require(finite_positive(v.tyre_friction) && v.tyre_friction <= 3.0, prefix + "tyre_friction", "in (0, 3]");
  require(std::isfinite(v.roll_influence) && v.roll_influence >= 0.0 && v.roll_influence <= 1.0,
          prefix + "roll_influence", "in [0, 1]");
  validate(v.powertrain, prefix + "powertrain.");
}

}  // namespace satsim::car
