#include "sim/car/pedal_env.h"

#include <cmath>
#include <stdexcept>

#include "core/numerical_error.h"
#include "sim/car/finite_check.h"
#include "sim/car/sensors.h"

namespace satsim::car {
namespace {

// Steps of at least `s` seconds; the 1e-9 keeps an exact multiple of dt from rounding up.
std::uint64_t steps_for(double s, double dt_s) {
  return static_cast<std::uint64_t>(std::ceil(s / dt_s - 1e-9));
}

void check_finite_step(const StepRecord& r, const ComfortMeasures& c, const std::string& label, double time_s) {
  if (const auto bad = first_non_finite(r, c)) [[unlikely]]
    throw NumericalError(label + ", " + time_text(time_s),
                         std::string(bad->name) + " (" + std::string(bad->column) + ") is " + value_text(bad->value));
}

}  // namespace

PedalObservation observation_of(const StepRecord& r) {
  return {r.state_bin, r.headway_s,   r.inverse_ttc_per_s, r.ego_speed_mps, r.lead_speed_mps,
          r.gap_m,     r.pedal_position, r.foot_force_N};
}

void set_reinforcer(const DecisionReward& spec, PedalStep& d) {
  double r;
  if (d.collision)
    r = -spec.collision_penalty;
  else if (spec.danger_penalty > 0.0 && d.danger_share > 0.0)
    r = -spec.danger_penalty * d.danger_share;
  else
    r = d.comfort.comfortable() && !d.force_off_gas ? spec.reward : 0.0;
  d.reinforcer = r;
  d.reward = r > 0.0 ? r : 0.0;
  d.penalty = r < 0.0 ? r : 0.0;
}

PedalEnv::PedalEnv(const PedalEnvModel& model, StepObserver* observer)
    : model_(model),
      observer_(observer),
      total_steps_(static_cast<std::uint64_t>(std::llround(model.duration_s / model.scene.world.dt_s))),
      min_hold_steps_(steps_for(model.hold.min_s, model.scene.world.dt_s)),
      max_hold_steps_(model.hold.max_s > 0.0 ? steps_for(model.hold.max_s, model.scene.world.dt_s) : 0) {}

double PedalEnv::time_s() const { return static_cast<double>(step_) * model_.scene.world.dt_s; }

PedalObservation PedalEnv::reset(PedalSeeds seeds) {
  lead_.emplace(make_lead_profile(model_.lead, seeds.lead));
  episode_seed_ = seeds.sim;
  step_ = 0;
  episode_start_s_ = 0.0;
  segment_started_ = true;
  return start_episode();
}

PedalObservation PedalEnv::reset() {
  if (!segment_started_ || !sim_->ended() || truncated())
    throw std::logic_error("PedalEnv::reset() without a seed continues a segment after a terminated step");
  episode_seed_ = derive_seed(episode_seed_, 1);  // the next episode's own draws
  episode_start_s_ = time_s();
  return start_episode();
}

PedalObservation PedalEnv::start_episode() {
  CarFollowingParams scene = model_.scene;
  scene.seed = episode_seed_;
  sim_.reset();  // the previous episode's world goes before the next is built
  sim_.emplace(scene, *lead_, model_.driver);
  const WorldParams& w = model_.scene.world;
  const SensorReading at_rest = sense(model_.scene.sensors, w.initial_gap_m, w.initial_speed_mps, w.initial_speed_mps);
  PedalObservation o;
  o.state_bin = at_rest.state_bin;
  o.headway_s = at_rest.headway_s;
  o.inverse_ttc_per_s = at_rest.inverse_ttc_per_s;
  o.ego_speed_mps = o.lead_speed_mps = w.initial_speed_mps;
  o.gap_m = w.initial_gap_m;
  o.pedal_position = sim_->pedal_state().position;
  o.foot_force_N = pedal_spring_force_N(model_.scene.pedal, o.pedal_position);  // the foot holds the spring
  state_ = o.state_bin;
  return o;
}

PedalStep PedalEnv::step(std::int32_t action) {
  if (!segment_started_ || truncated() || sim_->ended())
    throw std::logic_error(truncated() ? "PedalEnv::step after the segment's end"
                                       : "PedalEnv::step without a running episode (reset first)");
  const double dt = model_.scene.world.dt_s;
  CarFollowingSim& sim = *sim_;
  PedalStep d;
  d.state = state_;
  d.action = action;
  sim.set_haptic_action(action);
  std::uint64_t in_danger = 0;
  DecisionComfort comfort;
  const StepRecord* last = nullptr;
  while (!d.complete && step_ < total_steps_) {
    const StepRecord& r = physics_step(sim);
    check_finite_step(r, sim.comfort(), model_.label, static_cast<double>(step_ + 1) * dt);
    if (observer_ != nullptr) observer_->on_step({r, sim.comfort(), step_, episode_start_s_});
    last = &r;
    ++step_;
    ++d.steps;
    comfort.add(sim.comfort_entry());
    d.force_off_gas |= action != 0 && !sim.driver_output().foot_on_gas;
    in_danger += r.headway_s < model_.reward.danger_headway_s ? 1u : 0u;
    d.collision |= r.collision != 0;
    d.terminated = sim.ended();
    d.complete = d.collision || d.terminated || (d.steps >= min_hold_steps_ && r.state_bin != d.state) ||
                 (max_hold_steps_ > 0 && d.steps >= max_hold_steps_);
  }
  d.truncated = truncated();
  d.end_time_s = time_s();
  if (last != nullptr) d.next = observation_of(*last);
  state_ = d.next.state_bin;
  if (d.complete) {
    d.comfort = comfort.measures(model_.scene.comfort, dt);
    d.danger_share = static_cast<double>(in_danger) / static_cast<double>(d.steps);
    set_reinforcer(model_.reward, d);
  }
  return d;
}

}  // namespace satsim::car
