#include "runner/following_training.h"

#include "core/stop_request.h"
#include "learner/finite_guard.h"
#include "learner/satisficing_learner.h"
#include "runner/following_segment.h"
#include "sim/car/sensors.h"

namespace satsim::runner {

TrainingResult train_pedal(const config::FollowingScenario& s, const car::DriverProfile& trainer) {
  const auto actions = static_cast<std::uint32_t>(s.pedal.haptic_forces_N.size());
  learner::SatisficingLearner learner(car::kStateCount, actions, s.learner.params);
  TrainingResult out;
  out.learner_seed = derive_named_seed(s.seed, "learner");
  out.visits.assign(car::kStateCount, 0);
  Rng rng(out.learner_seed);

  SegmentSpec seg;
  if (s.trainer.kind == config::TrainerSpec::Kind::Scripted)
    seg.driver = s.trainer.scripted;
  else
    seg.driver = trainer.driver;
  seg.distracted = s.trainer.distracted;
  seg.eye_off_median_s = trainer.distraction.eyes_off.median_s;
  seg.sim_seed = derive_named_seed(trainer.seed, "train");
  seg.lead_seed = derive_named_seed(s.seed, "lead_train");
  seg.duration_s = s.phases.train_duration_s;
  seg.hold_s = s.learner.train_hold_s;
  seg.label = "training";

  std::uint64_t epoch = 0;
  const learner::ActionMask all_actions = (learner::ActionMask{1} << actions) - 1u;
  std::vector<learner::ActionMask> tried(car::kStateCount, 0);
  auto choose = [&](std::int32_t state) {
    throw_if_stop_requested();  // at every decision; a stopped training runs again on resume
    const auto i = static_cast<std::size_t>(state);
    ++out.visits[i];
    if (s.learner.try_each_action_first && tried[i] != all_actions) {
      const learner::ActionMask untried = all_actions & ~tried[i];
      const learner::ActionId a = learner::nth_member(untried, rng.below(learner::set_size(untried)));
      tried[i] |= learner::ActionMask{1} << a;
      return a;
    }
    return learner.explore(static_cast<learner::StateId>(state), rng);
  };
  auto decided = [&](const Decision& d) {
    const bool in_danger = s.learner.danger_penalty > 0.0 && d.danger_share > 0.0;
    const double r = d.collision ? -s.learner.collision_penalty
                     : in_danger ? -s.learner.danger_penalty * d.danger_share
                                 : s.learner.reward * d.comfort_share;
    out.rewarded_decisions += r > 0.0 ? 1u : 0u;
    out.penalised_decisions += r < 0.0 ? 1u : 0u;
    learner.begin_epoch(epoch++);
    learner.update(static_cast<learner::StateId>(d.state), static_cast<learner::ActionId>(d.action), r,
                   static_cast<learner::StateId>(d.next_state), d.collision || d.episode_ended, rng);
    learner::check_finite_update(learner.tables(), static_cast<learner::StateId>(d.state),
                                 static_cast<learner::ActionId>(d.action), [&] {
                                   return "pedal learner, decision " + std::to_string(epoch - 1) + ", " +
                                          time_text(d.end_time_s);
                                 });
  };
  SegmentResult r = drive_segment(s, seg, true, choose, decided);
  out.decisions = r.decisions;
  out.metrics = r.metrics;
  out.log_csv = std::move(r.log_csv);
  out.tables = learner.tables();
  return out;
}

}  // namespace satsim::runner
