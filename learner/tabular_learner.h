#pragma once
// The one compile-time interface of every tabular learner (SatisficingLearner, QLearner,
// NormalizedSoftmaxLearner). Runners are templates over it, so the hot step is a direct,
// inlinable call: no virtual dispatch, no std::function.
//
// Protocol of one learning epoch (the paper's Figure 3):
//   learner.begin_epoch(epoch);                 // alpha_t, H_t for this epoch
//   repeat until the episode ends:
//     a = learner.explore(s, rng);              // behaviour policy
//     (r, s', terminal) = world.step(s, a);
//     learner.update(s, a, r, s', terminal, rng);
// Test trials call test_action(s, rng), which never changes the tables.

#include <concepts>
#include <cstdint>
#include <span>

#include "core/rng.h"
#include "learner/learner_params.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

template <class T>
concept TabularLearner = requires(T learner, const T& const_learner, StateId s, ActionId a, double reward,
                                  bool terminal, std::uint64_t epoch, Rng& rng) {
  { learner.begin_epoch(epoch) } -> std::same_as<void>;
  { learner.explore(s, rng) } -> std::same_as<ActionId>;
  { learner.update(s, a, reward, s, terminal, rng) } -> std::same_as<void>;
  { const_learner.test_action(s, rng) } -> std::same_as<ActionId>;
  { const_learner.exploration_set_size(s) } -> std::same_as<std::uint32_t>;
  // Probability of each action under the behaviour policy in state s (zero past num_actions).
  { const_learner.behaviour_probabilities(s) } -> std::same_as<ActionValues>;
  { const_learner.tables() } -> std::same_as<const Tables&>;
  { learner.tables() } -> std::same_as<Tables&>;
  { const_learner.params() } -> std::same_as<const LearnerParams&>;
  { const_learner.num_states() } -> std::same_as<std::uint32_t>;
  { const_learner.num_actions() } -> std::same_as<std::uint32_t>;
  { const_learner.alpha() } -> std::same_as<double>;  // alpha_t of the current epoch
};

}  // namespace satsim::learner
