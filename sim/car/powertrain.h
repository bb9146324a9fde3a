#pragma once
// Longitudinal force model of one car: engine torque map with an automatic gearbox,
// brakes, aerodynamic drag and rolling resistance. Pure functions of the (immutable)
// parameters and the current speed; no Bullet types, so drivers and controllers can
// use the same map the physics uses.
//
// Engine (Astrom & Murray, "Feedback Systems", 2nd ed., Sec. 4.1, cruise control):
//   F_engine = alpha_n * u * T(alpha_n * v),   T(w) = Tm * (1 - beta * (w / wm - 1)^2), clipped at 0,
// where u in [0, 1] is the throttle, v the forward speed and alpha_n the ratio of engine
// speed to vehicle speed in gear n (gear ratio times final drive over wheel radius,
// in rad/s per m/s = 1/m). The gear is chosen from the speed alone: the one that keeps the
// engine closest to wm, its peak-torque speed (see gear_for_speed).

#include <array>
#include <cstddef>
#include <string>

namespace satsim::car {

struct VehicleParams;

struct PowertrainParams {
  double max_torque_Nm = 190.0;       // Tm, Astrom & Murray
  double peak_omega_radps = 420.0;    // wm: engine speed of peak torque, Astrom & Murray
  double beta = 0.4;                  // torque-curve droop, Astrom & Murray
  // alpha_n = engine rad/s per vehicle m/s in gears 1..5 (Astrom & Murray: 40, 25, 16, 12, 10).
  std::array<double, 5> gear_ratios_radpm = {40.0, 25.0, 16.0, 12.0, 10.0};
  // Full brake pedal gives this deceleration (dry asphalt emergency stop is about 8-9 m/s^2;
  // kept below the tyre limit mu*g so a full stop does not lock the wheels).
  double max_brake_decel_mps2 = 8.0;
};

// Gear index 0..4 (gear 1..5) for a forward speed: the gear whose engine speed
// alpha_n * v is closest to peak_omega_radps (ties, such as at standstill, go to the lower gear). Negative
// speeds count as 0 (first gear).
std::size_t gear_for_speed(const PowertrainParams& p, double speed_mps);

// Engine torque T(w) in N*m at full throttle, clipped at 0 (no engine braking modelled).
double engine_torque_Nm(const PowertrainParams& p, double omega_radps);

// Tractive force in N at the road for throttle u in [0, 1] (clamped) and forward speed
// (negative taken as 0), in the gear from gear_for_speed. Linear in u.
double engine_force_N(const PowertrainParams& p, double throttle_0to1, double speed_mps);

// Deceleration in m/s^2 commanded by a brake pedal in [0, 1] (clamped): brake * max_brake_decel_mps2.
double brake_decel_mps2(const PowertrainParams& p, double brake_0to1);

// Aerodynamic drag 0.5 * rho * Cd * A * v^2 in N, opposing the motion (sign of v).
double drag_force_N(const VehicleParams& v, double speed_mps);

// Rolling resistance Cr * m * g in N while moving, opposing the motion; 0 at exactly 0 m/s.
double rolling_resistance_N(const VehicleParams& v, double speed_mps);

// Drag plus rolling resistance in N (positive opposes forward motion).
double resistance_force_N(const VehicleParams& v, double speed_mps);

// Deceleration in m/s^2 (positive = slowing) of a forward-moving car at zero throttle and
// zero brake: (drag + rolling) / m. No engine drag torque is modelled.
double engine_braking_decel_mps2(const VehicleParams& v, double speed_mps);

// Throws std::invalid_argument naming the field (prefix + "beta", ...) when out of range.
void validate(const PowertrainParams& p, const std::string& prefix = "powertrain.");

}  // namespace satsim::car
