#pragma once
// Section 5.1: training the haptic pedal on one driver.
//
// The loop has the gridworld's shape: reset the environment (sim/car/pedal_env.h), then
// per decision: action = behaviour policy (state), step = env.step(action), the learner's
// update, state = the step's next state (or the next episode's start after a terminated one).
//
// How decisions map onto the updates (2)-(3) of satisficing Q-learning:
// - A decision (a PedalEnv step) is one learning step: theta = the state bin it started
//   in, a = the action explored uniformly from the strongly satisficing set of theta,
//   theta' = the state bin on its last physics step.
// - Its reinforcer r is the env's (PedalStep::reinforcer): -collision_penalty if a
//   collision happened while it was held (L gets the penalty, (3)); otherwise +reward when
//   the decision was comfortable and its force never acted on a foot off the gas, else 0;
//   rewards feed G only, (2). A decision that ends in a collision has a terminal next state
//   (no future value): the scene after the reset is a new start.
// - The epoch t of H_t = H * 0.999^t (Section 3.6) is the decision count: decision t is
//   updated after begin_epoch(t). alpha is constant (0.1, Section 5.1) so only the
//   tremble depends on t; with decisions of ~0.7-3 s the tremble is negligible after the
//   first ~2-3 simulated hours, i.e. it matters for the whole 15-minute run.
// Two departures from Section 5.1, off by default: reward.danger_penalty turns time under
// the danger headway into a penalty (the paper penalises collisions only, which a careful
// trainer rarely has), and learner.min_tries_per_action = k tries every action of a state
// k times, in random order, before the strongly satisficing set takes over
// (learner::TryEveryActionFirst; the set
// otherwise keeps the first action tried when rewards are plentiful and penalties absent:
// the reward-rich lock-in). The danger share is of the decision's physics steps.
// The learner's random stream is derive_named_seed(learner.seed, "learner") when
// learner.seed is set, else derive_named_seed(root seed, "learner"): the same trainer can
// be trained again with other exploration draws.

#include <cstdint>
#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "learner/tables.h"
#include "runner/following/metrics.h"
#include "sim/car/population.h"

namespace satsim::runner {

struct TrainingResult {
  learner::Tables tables;
  std::uint64_t decisions = 0;
  std::vector<std::uint64_t> visits;  // decisions started per state bin (81)
  std::uint64_t rewarded_decisions = 0;
  std::uint64_t penalised_decisions = 0;
  SegmentMetrics metrics;
  std::string log_csv;
  std::uint64_t learner_seed = 0;
  std::uint64_t states_visited = 0;           // state bins in which a decision started
  std::uint64_t states_one_action_tried = 0;  // ... of them, those in which only one action was ever tried
};

// The seed of the learner's exploration stream (see above).
std::uint64_t following_learner_seed(const config::FollowingScenario& s);

// Trains a satisficing learner on `trainer` (synthetic: population member 0; ignored for a
// scripted trainer) for s.simulation.train_duration_s.
TrainingResult train_pedal(const config::FollowingScenario& s, const car::DriverProfile& trainer);

}  // namespace satsim::runner
