#include "runner/following/training.h"

#include "core/numerical_error.h"
#include "core/stop_request.h"
#include "learner/finite_guard.h"
#include "learner/policy.h"
#include "learner/satisficing_learner.h"
#include "runner/following/env.h"
#include "runner/following/recorder.h"
#include "sim/car/sensors.h"

namespace satsim::runner {

TrainingResult train_pedal(const config::FollowingScenario& s, const car::DriverProfile& trainer) {
  const auto actions = static_cast<std::uint32_t>(s.pedal.haptic_forces_N.size());
  learner::SatisficingLearner learner(car::kStateCount, actions, s.learner.params);
  learner::TryEveryActionFirst behaviour(car::kStateCount, actions,
                                         static_cast<std::uint32_t>(s.learner.min_tries_per_action));
  TrainingResult out;
  out.learner_seed = following_learner_seed(s);
  Rng rng(out.learner_seed);

  const car::PedalEnvModel model = training_env_model(s, trainer);
  SegmentRecorder recorder(model, s.output.log_rate_hz, true);
  car::PedalEnv env(model, &recorder);
  auto state = static_cast<learner::StateId>(env.reset(training_seeds(s, trainer)).state_bin);
  while (!env.truncated()) {
    throw_if_stop_requested();  // at every decision; a stopped training runs again on resume
    const learner::ActionId a = behaviour(learner, state, rng);
    const car::PedalStep d = env.step(static_cast<std::int32_t>(a));
    if (d.complete) {  // a decision the segment's end cut short is dropped
      const auto next = static_cast<learner::StateId>(d.next.state_bin);
      out.rewarded_decisions += d.reinforcer > 0.0 ? 1u : 0u;
      out.penalised_decisions += d.reinforcer < 0.0 ? 1u : 0u;
      learner.begin_epoch(out.decisions++);
      learner.update(state, a, d.reinforcer, next, d.collision || d.terminated, rng);
      learner::check_finite_update(learner.tables(), state, a, [&] {
        return "pedal learner, decision " + std::to_string(out.decisions - 1) + ", " + time_text(d.end_time_s);
      });
    }
    if (d.truncated) break;
    state = static_cast<learner::StateId>(d.terminated ? env.reset().state_bin : d.next.state_bin);
  }
  out.metrics = recorder.metrics();
  out.log_csv = recorder.take_log();
  out.tables = learner.tables();
  out.visits.resize(car::kStateCount);
  for (learner::StateId st = 0; st < car::kStateCount; ++st) {
    out.visits[st] = behaviour.visits(st);
    out.states_visited += out.visits[st] > 0 ? 1u : 0u;
    out.states_one_action_tried += behaviour.actions_tried(st) == 1 ? 1u : 0u;
  }
  return out;
}

std::uint64_t following_learner_seed(const config::FollowingScenario& s) {
  return s.learner.seed != 0 ? derive_named_seed(s.learner.seed, "learner") : derive_named_seed(s.seed, "learner");
}

}  // namespace satsim::runner
