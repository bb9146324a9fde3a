#include "sim/car/car_following_sim.h"

#include <stdexcept>
#include <type_traits>

namespace satsim::car {

namespace {

const DistractionParams& checked(const DistractionParams& d) {
  check_distraction_params(d);
  return d;
}

}  // namespace

CarFollowingSim::Driver CarFollowingSim::make_driver(const CarFollowingParams& p, const DriverSetup& setup) {
  if (const auto* synthetic = std::get_if<SyntheticDriverParams>(&setup)) {
    return Driver(std::in_place_type<SyntheticDriver>, *synthetic, p.ego_vehicle, p.pedal, p.world.dt_s);
  }
  return Driver(std::in_place_type<ScriptedDriver>, std::get<ScriptedDriverParams>(setup), p.ego_vehicle,
                p.pedal, p.world.dt_s);
}

CarFollowingSim::CarFollowingSim(const CarFollowingParams& params, LeadProfile lead, const DriverSetup& driver)
    : params_(params),
      lead_profile_(std::move(lead)),
      world_(params.world, params.lead_vehicle, params.ego_vehicle),
      lead_controller_(params.lead_controller, params.lead_vehicle, params.world.dt_s),
      driver_(make_driver(params, driver)),
      noise_rng_(derive_named_seed(params.seed, "driver_noise")),
      glance_rng_(derive_named_seed(params.seed, "glances")),
      distraction_(std::holds_alternative<SyntheticDriverParams>(driver) ? checked(params.distraction)
                                                                         : DistractionParams{},
                   glance_rng_),
      comfort_(params.comfort, params.world.dt_s) {
  check_pedal_params(params.pedal);
  check_sensor_params(params.sensors);
  check_comfort_params(params.comfort);
  pedal_.position = throttle_for_accel(params.ego_vehicle, 0.0, params.world.initial_speed_mps);
}

const DriverOutput& CarFollowingSim::driver_output() const {
  return std::visit([](const auto& d) -> const DriverOutput& { return d.output(); }, driver_);
}

void CarFollowingSim::set_haptic_action(int action) {
  const double before_N = pedal_haptic_force_N(params_.pedal, action_);
  const double after_N = pedal_haptic_force_N(params_.pedal, action);  // range check
  if (after_N - before_N >= params_.distraction.alert.onset_N) distraction_.cue(params_.distraction.alert.response_s);
  action_ = action;
}

const StepRecord& CarFollowingSim::step() {
  if (world_.ended()) throw std::logic_error("CarFollowingSim::step after the episode ended");
  control_lead();
  const bool eyes_on = distraction_.step(params_.world.dt_s, glance_rng_);
  const DriverOutput& out = drive(eyes_on);
  const PedalStepResult pedal = move_pedal(out);
  control_ego(out);
  world_.step();
  const SensorReading sensed =
      sense(params_.sensors, world_.bumper_gap_m(), world_.state(VehicleId::Ego).speed_mps,
            world_.state(VehicleId::Lead).speed_mps);
  // Off the gas pedal (braking or between pedals) the foot does no work on it.
  const bool on_gas = out.foot_on_gas;
  comfort_.update({on_gas ? pedal.foot_force_N : 0.0,
                   on_gas ? pedal_spring_force_N(params_.pedal, pedal_.position) : 0.0,
                   on_gas ? pedal_.velocity_per_s : 0.0, pedal.haptic_force_N,
                   on_gas ? out.foot.target_position - pedal_.position : 0.0});
  record(sensed, pedal, out, eyes_on);
  return record_;
}

void CarFollowingSim::control_lead() {
  world_.set_controls(VehicleId::Lead, lead_controller_.control(lead_profile_, world_.time_s(),
                                                                world_.state(VehicleId::Lead)));
}

const DriverOutput& CarFollowingSim::drive(bool eyes_on) {
  DriverObservation obs;
  obs.time_s = world_.time_s();
  obs.ego_speed_mps = world_.state(VehicleId::Ego).speed_mps;
  obs.lead_speed_mps = world_.state(VehicleId::Lead).speed_mps;
  obs.gap_m = world_.bumper_gap_m();
  obs.pedal_position = pedal_.position;
  return std::visit(
      [&](auto& d) -> const DriverOutput& {
        if constexpr (std::is_same_v<std::decay_t<decltype(d)>, SyntheticDriver>) {
          return d.step(obs, eyes_on, noise_rng_);
        } else {
          return d.step(obs);
        }
      },
      driver_);
}

PedalStepResult CarFollowingSim::move_pedal(const DriverOutput& out) {
  return pedal_step(params_.pedal, pedal_, out.foot, pedal_haptic_force_N(params_.pedal, action_),
                    params_.world.dt_s);
}

void CarFollowingSim::control_ego(const DriverOutput& out) {
  world_.set_controls(VehicleId::Ego, VehicleControls{pedal_.position, out.brake});
}

void CarFollowingSim::record(const SensorReading& sensed, const PedalStepResult& pedal, const DriverOutput& out,
                             bool eyes_on) {
  const VehicleState lead = world_.state(VehicleId::Lead);
  const VehicleState ego = world_.state(VehicleId::Ego);
  StepRecord& r = record_;
  r.time_s = world_.time_s();
  r.lead_position_m = lead.position_m;
  r.ego_position_m = ego.position_m;
  r.lead_speed_mps = lead.speed_mps;
  r.ego_speed_mps = ego.speed_mps;
  r.lead_accel_mps2 = lead.accel_mps2;
  r.ego_accel_mps2 = ego.accel_mps2;
  r.gap_m = world_.bumper_gap_m();
  r.headway_s = sensed.headway_s;
  r.inverse_ttc_per_s = sensed.inverse_ttc_per_s;
  r.headway_bin = sensed.headway_bin;
  r.inverse_ttc_bin = sensed.inverse_ttc_bin;
  r.state_bin = sensed.state_bin;
  r.pedal_position = pedal_.position;
  r.brake_pedal = out.brake;
  r.foot_force_N = pedal.foot_force_N;
  r.haptic_force_N = pedal.haptic_force_N;
  r.action = action_;
  r.reward = comfort_.measures().comfortable() ? 1.0 : 0.0;
  r.eyes_on_road = eyes_on ? 1 : 0;
  r.collision = world_.collision_this_step() ? 1 : 0;
}

}  // namespace satsim::car
