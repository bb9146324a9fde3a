#pragma once
// The scenario's pedal environments (sim/car/pedal_env.h): the model and the seeds of the
// training segment and of a test subject's two segments. Each model is copied from the
// scenario's own structs once per segment, unchanged (the haptic forces are s.pedal, the
// holds s.learner, the sensors s.learner.sensors, the reward s.reward and
// s.phases.danger_headway_s); the env's episodes share it.
//
// Seeds (Sections 5.1-5.2, unchanged since the first runs):
// - training: driver noise and glances from derive_named_seed(trainer seed, "train"), the
//   lead's random braking from derive_named_seed(root, "lead_train");
// - subject i's segment at position k (0 first, 1 second; k = 0 for both when
//   phases.test.common_seeds): derive_named_seed(subject seed, "segment", k) and
//   derive_named_seed(root, "lead_segment", 2 i + k).

#include <string>

#include "config/following_scenario.h"
#include "sim/car/pedal_env.h"
#include "sim/car/population.h"

namespace satsim::runner {

// Training on `trainer` (synthetic: population member 0; a scripted trainer drives its trace).
car::PedalEnvModel training_env_model(const config::FollowingScenario& s, const car::DriverProfile& trainer);
car::PedalSeeds training_seeds(const config::FollowingScenario& s, const car::DriverProfile& trainer);

// A test segment of `subject`; `label` names it in errors ("subject 3, haptic segment").
car::PedalEnvModel test_env_model(const config::FollowingScenario& s, const car::DriverProfile& subject,
                                  std::string label);
car::PedalSeeds test_seeds(const config::FollowingScenario& s, const car::DriverProfile& subject, int position);

// Whether `subject` drives its haptic segment first (position 0, the passive one at 1): one
// bernoulli(0.5) draw from Rng(derive_named_seed(root, "order", subject index)).
bool haptic_first(const config::FollowingScenario& s, const car::DriverProfile& subject);

}  // namespace satsim::runner
