#pragma once
// Satisficing Q-learning, exactly as Section 3 of the paper (Figure 3).
//
// Per state it learns G (rewards only, (2)) and L (penalties only, (3)), normalises them to
// mu_A and mu_R ((4), (5)) and explores uniformly over the strongly satisficing set (1).
// Both updates use the same future action v' of (6) at the next state, and no future value
// when the next state is terminal. After each update every action a' of the updated state
// gets L(a', s) += eta, eta ~ U[0, H_t) independently (Section 3.6), with
// H_t = H * decay^epoch. Set definitions and tie rules: learner/satisficing_sets.h.

#include <cstdint>

#include "core/rng.h"
#include "learner/gain_loss_update.h"
#include "learner/learner_params.h"
#include "learner/satisficing_sets.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

class SatisficingLearner {
 public:
  // Allocates the tables once (G = L = params.initial_value). Throws std::invalid_argument
  // for invalid params or sizes (1 <= num_actions <= kMaxActions).
  SatisficingLearner(std::uint32_t num_states, std::uint32_t num_actions, const LearnerParams& params);

  // Sets alpha_t = params.alpha.at(epoch) and H_t = tremble_scale(params, epoch).
  void begin_epoch(std::uint64_t epoch);

  // Uniform over the strongly satisficing set of s (one rng draw).
  ActionId explore(StateId s, Rng& rng);

  // (2), (3) with v' from (6) at `next` (unused when next_is_terminal), then the tremble of
  // L over every action of s (num_actions rng draws; none when H_t = 0).
  void update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal, Rng& rng);

  // Test trials (Section 4): uniform over the strongly satisficing set.
  ActionId test_action(StateId s, Rng& rng) const;

  // A departure test rule (learner/test_rule.h): uniform over the strongly satisficing
  // actions of largest mu_A - mu_R, the margin (6) maximises (one rng draw, as test_action).
  ActionId largest_margin_action(StateId s, Rng& rng) const;

  // The Section 5.2 deterministic policy at s (see preferred_or_most_acceptable).
  ActionId preferred_action(StateId s, ActionId preferred) const;

  // |strongly satisficing set of s|.
  std::uint32_t exploration_set_size(StateId s) const { return set_size(strongly_satisficing(s)); }
  ActionValues behaviour_probabilities(StateId s) const;

  // mu_A, mu_R of s and its sets, for inspection and rendering.
  ActionValues mu_A(StateId s) const { return normalise(tables_.g_row(s)); }
  ActionValues mu_R(StateId s) const { return normalise(tables_.l_row(s)); }
  ActionMask strongly_satisficing(StateId s) const;
  ActionMask satisficing(StateId s) const;

  // Mutable access (loading tables, tests) forgets the set cached for the next explore().
  // Contract: call tables() again for edits made after an explore() or update(); do not
  // edit through a reference kept from before them.
  const Tables& tables() const { return tables_; }
  Tables& tables() {
    cached_state_ = kNoState;
    return tables_;
  }
  const LearnerParams& params() const { return params_; }
  std::uint32_t num_states() const { return tables_.num_states(); }
  std::uint32_t num_actions() const { return tables_.num_actions(); }
  double alpha() const { return step_.alpha; }
  double tremble() const { return step_.tremble; }  // H_t of the current epoch

 private:
  LearnerParams params_;
  Tables tables_;
  GainLossStep step_;  // alpha_t, H_t of the current epoch
  // update() computes the strongly satisficing set of `next` for v'; the explore() that
  // follows at that state reuses it while the state's row is unchanged (next != s).
  // Pure memoisation: results are identical without it.
  static constexpr StateId kNoState = ~StateId{0};
  StateId cached_state_ = kNoState;
  ActionMask cached_set_ = 0;
};

}  // namespace satsim::learner
