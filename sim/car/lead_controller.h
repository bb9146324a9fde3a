#pragma once
// Speed controller of the lead car on its own powertrain: feed-forward of the profile's
// target acceleration and of the car's drag and rolling resistance, plus PI feedback on
// the speed error. The requested road force goes to the engine (through the inverse of
// the torque map at the current speed) when positive, to the brakes when negative.
// Stateful (the integrator); one call per physics step.

#include <string>

#include "sim/car/lead_profile.h"
#include "sim/car/road_world.h"
#include "sim/car/vehicle_params.h"

namespace satsim::car {

struct LeadControllerParams {
  double kp_per_s = 1.5;            // m/s^2 of demand per m/s of speed error
  double ki_per_s2 = 0.3;           // m/s^2 of demand per m of integrated speed error
  double integral_limit_mps = 2.0;  // |integral of speed error| cap (anti-windup)
  double hold_speed_mps = 0.2;      // below this with a target of ~0: hold the brake
  double hold_brake = 0.4;          // brake pedal used to hold at standstill
};

void validate(const LeadControllerParams& p, const std::string& prefix = "lead.controller.");

class LeadController {
 public:
  LeadController(const LeadControllerParams& params, const VehicleParams& lead, double dt_s);

  // Pedals for the step starting at time_s, given the lead's state at that time.
  VehicleControls control(const LeadProfile& profile, double time_s, const VehicleState& lead);

  void reset() { integral_mps_ = 0.0; }

 private:
  LeadControllerParams params_;
  VehicleParams vehicle_;
  double dt_s_;
  double integral_mps_ = 0.0;
};

}  // namespace satsim::car
