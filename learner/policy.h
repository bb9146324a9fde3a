#pragma once
// Policies as objects of their own: what picks the action in a state, apart from the
// learner whose values it reads. A runner asks a policy, never re-derives the rule, so a
// picture, a replay and an experiment that show "the policy" show the same one.
//
// - StatePolicy: one fixed action per state, e.g. the Section 5.2 rule applied once to
//   learned tables (preferred_or_most_acceptable_policy). No randomness.
// - TryEveryActionFirst: a behaviour policy for learning. Every action of a state is
//   tried k times, in random order, before the learner's own explore() takes over
//   (k = 0: explore() alone). It counts the tries, which also gives the visits per state.

#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

class StatePolicy {
 public:
  StatePolicy() = default;
  explicit StatePolicy(std::vector<ActionId> actions) : actions_(std::move(actions)) {}

  ActionId operator()(StateId s) const { return actions_[s]; }  // s < num_states()
  std::uint32_t num_states() const { return static_cast<std::uint32_t>(actions_.size()); }
  std::span<const ActionId> actions() const { return actions_; }
  // States whose action is not `a` (for a pedal: the states in which it pushes).
  std::uint32_t states_not_choosing(ActionId a) const;

 private:
  std::vector<ActionId> actions_;
};

// Section 5.2 on every state of G/L `tables`: `preferred` when it is strongly satisficing,
// else the satisficing action of maximal mu_A (learner/satisficing_sets.h,
// preferred_or_most_acceptable). Computed once, so acting on it draws no randomness.
StatePolicy preferred_or_most_acceptable_policy(const Tables& tables, double caution_q, ActionId preferred);

class TryEveryActionFirst {
 public:
  TryEveryActionFirst(std::uint32_t num_states, std::uint32_t num_actions, std::uint32_t tries_per_action)
      : actions_(num_actions), k_(tries_per_action), tries_(std::size_t{num_states} * num_actions, 0) {}

  // An action of s tried fewer than k times, uniformly (one rng.below draw),
  // while there is one; else learner.explore(s, rng) (its own draws). Counts the try.
  template <class Learner>
  ActionId operator()(Learner& learner, StateId s, Rng& rng) {
    const std::size_t row = std::size_t{s} * actions_;
    ActionMask short_of_k = 0;
    for (std::uint32_t a = 0; a < actions_; ++a)
      if (tries_[row + a] < k_) short_of_k |= ActionMask{1} << a;
    const ActionId a = short_of_k != 0 ? nth_member(short_of_k, rng.below(set_size(short_of_k)))
                                       : learner.explore(s, rng);
    ++tries_[row + a];
    return a;
  }

  std::uint32_t tries(StateId s, ActionId a) const { return tries_[std::size_t{s} * actions_ + a]; }
  std::uint64_t visits(StateId s) const;                // actions chosen in s (= the sum of its tries)
  std::uint32_t actions_tried(StateId s) const;         // distinct actions chosen in s at least once

 private:
  std::uint32_t actions_;
  std::uint32_t k_;
  std::vector<std::uint32_t> tries_;  // [s * actions + a]
};

}  // namespace satsim::learner
