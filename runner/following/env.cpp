#include "runner/following/env.h"

#include "core/rng.h"

namespace satsim::runner {
namespace {

// Everything but the driver, the segment's length and its hold.
car::PedalEnvModel scenario_model(const config::FollowingScenario& s, bool distracted, double eye_off_median_s) {
  car::PedalEnvModel m;
  car::CarFollowingParams& p = m.scene;
  p.world = s.world;
  p.lead_vehicle = s.vehicles.lead;
  p.ego_vehicle = s.vehicles.ego;
  p.lead_controller = s.lead.controller;
  p.pedal = s.pedal;
  p.sensors = s.learner.sensors;
  p.comfort = s.reward.comfort;
  p.distraction = s.drivers.distraction;
  p.distraction.enabled = distracted;
  p.distraction.eyes_off.median_s = eye_off_median_s;
  m.lead = s.lead;
  m.hold.max_s = s.learner.max_hold_s;
  m.reward = {s.reward.reward, s.reward.collision_penalty, s.reward.danger_penalty, s.phases.danger_headway_s};
  return m;
}

}  // namespace

car::PedalEnvModel training_env_model(const config::FollowingScenario& s, const car::DriverProfile& trainer) {
  car::PedalEnvModel m = scenario_model(s, s.phases.train.distracted, trainer.distraction.eyes_off.median_s);
  if (s.drivers.trainer == config::DriversSpec::Trainer::Scripted)
    m.driver = s.drivers.scripted;
  else
    m.driver = trainer.driver;
  m.duration_s = s.simulation.train_duration_s;
  m.hold.min_s = s.learner.train_hold_s;
  m.label = "training";
  return m;
}

car::PedalSeeds training_seeds(const config::FollowingScenario& s, const car::DriverProfile& trainer) {
  return {derive_named_seed(trainer.seed, "train"), derive_named_seed(s.seed, "lead_train")};
}

car::PedalEnvModel test_env_model(const config::FollowingScenario& s, const car::DriverProfile& subject,
                                  std::string label) {
  car::PedalEnvModel m = scenario_model(s, s.phases.subjects_distracted, subject.distraction.eyes_off.median_s);
  m.driver = subject.driver;
  m.duration_s = s.simulation.test_duration_s;
  m.hold.min_s = s.learner.test_hold_s;
  m.label = std::move(label);
  return m;
}

car::PedalSeeds test_seeds(const config::FollowingScenario& s, const car::DriverProfile& subject, int position) {
  const auto i = static_cast<std::uint64_t>(subject.index);
  const auto k = static_cast<std::uint64_t>(s.phases.common_seeds ? 0 : position);
  return {derive_named_seed(subject.seed, "segment", k), derive_named_seed(s.seed, "lead_segment", 2 * i + k)};
}

bool haptic_first(const config::FollowingScenario& s, const car::DriverProfile& subject) {
  Rng order(derive_named_seed(s.seed, "order", static_cast<std::uint64_t>(subject.index)));
  return order.bernoulli(0.5);
}

}  // namespace satsim::runner
