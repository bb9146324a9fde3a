#pragma once
// Immutable description of one car: mass, resistance coefficients, body size,
// suspension and tyres, and its powertrain. Defaults in one place, each with its source.
// The physics (RoadWorld) builds a btRaycastVehicle from it; nothing here changes
// during a run.

#include <string>

#include "sim/car/powertrain.h"

namespace satsim::car {

// Standard gravity; the world and the rolling-resistance formula share it.
inline constexpr double kGravity_mps2 = 9.81;

struct VehicleParams {
  // Mid-size car of Astrom & Murray's cruise-control model (Feedback Systems, Sec. 4.1).
  double mass_kg = 1600.0;
  double drag_coefficient = 0.32;     // Cd, Astrom & Murray
  double frontal_area_m2 = 2.4;       // A, Astrom & Murray
  double rolling_resistance = 0.01;   // Cr, Astrom & Murray
  double air_density_kgpm3 = 1.2;     // rho at sea level, 20 C (Astrom & Murray use 1.3)

  // Body box (a typical mid-size saloon, e.g. 4.7 x 1.8 x 1.45 m).
  double length_m = 4.7;
  double width_m = 1.8;
  double body_height_m = 1.25;        // height of the collision box
  double ground_clearance_m = 0.2;    // box bottom above the road at ride height
  double com_height_m = 0.55;         // centre of mass above the road at ride height

  // Wheels and suspension (Bullet's raycast-vehicle conventions: stiffness and damping
  // are per unit chassis mass, so the same values suit any mass).
  double wheelbase_m = 2.8;
  double track_m = 1.55;
  double wheel_radius_m = 0.31;       // 205/55 R16 tyre
  double suspension_rest_m = 0.3;     // spring rest length
  double suspension_stiffness = 20.0; // (N/m)/kg: 1.4 Hz body bounce (Bullet's vehicle demo)
  double damping_compression = 4.4;   // (N*s/m)/kg, Bullet's vehicle demo
  double damping_relaxation = 2.3;    // (N*s/m)/kg, Bullet's vehicle demo
  double max_suspension_travel_m = 0.2;
  double tyre_friction = 1.0;         // mu, dry asphalt (Bullet's default of 10.5 is unphysical)
  double roll_influence = 0.1;        // Bullet: scales the roll torque of side forces
  bool front_wheel_drive = true;      // driven axle

  PowertrainParams powertrain;
};

// Throws std::invalid_argument naming the field ("vehicle.mass_kg", ...) when a value is
// out of range. `prefix` is prepended to field names, e.g. "ego." or "lead."; the powertrain's
// fields get prefix + "powertrain.". (Defined in powertrain.cpp with the resistance formulas.)
void validate(const VehicleParams& v, const std::string& prefix = "vehicle.");

}  // namespace satsim::car
