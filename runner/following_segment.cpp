#include "runner/following_segment.h"

#include <algorithm>

#include "sim/car/sensors.h"

namespace satsim::runner {

car::CarFollowingParams sim_params(const config::FollowingScenario& s, const SegmentSpec& seg) {
  car::CarFollowingParams p;
  p.world = s.world;
  p.lead_vehicle = s.lead_vehicle;
  p.ego_vehicle = s.ego_vehicle;
  p.lead_controller = s.lead.controller;
  p.pedal = s.pedal;
  p.sensors = s.sensors;
  p.comfort = s.comfort;
  p.distraction = s.distraction;
  p.distraction.enabled = seg.distracted;
  p.distraction.eyes_off.median_s = seg.eye_off_median_s;
  p.seed = seg.sim_seed;
  return p;
}

car::LeadProfile lead_profile(const config::LeadSpec& lead, std::uint64_t seed) {
  switch (lead.kind) {
    case config::LeadSpec::Kind::Constant: return car::LeadProfile::constant(lead.constant_speed_mps);
    case config::LeadSpec::Kind::Sinusoid: return car::LeadProfile::sinusoid(lead.sinusoid);
    case config::LeadSpec::Kind::StopAndGo: return car::LeadProfile::stop_and_go(lead.stop_and_go);
    case config::LeadSpec::Kind::Schedule: return car::LeadProfile::schedule(lead.schedule);
    case config::LeadSpec::Kind::RandomBraking: break;
  }
  Rng rng(seed);
  return car::LeadProfile::random_braking(lead.random_braking, rng);
}

std::int32_t initial_state(const config::FollowingScenario& s) {
  return car::sense(s.sensors, s.world.initial_gap_m, s.world.initial_speed_mps, s.world.initial_speed_mps)
      .state_bin;
}

std::uint64_t log_every_steps(double log_rate_hz, double dt_s) {
  if (log_rate_hz <= 0.0) return 1;
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (log_rate_hz * dt_s))));
}

}  // namespace satsim::runner
