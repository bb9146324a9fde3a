#pragma once
// The Section 4.4 ablation ("Is it satisficing or normalizing?"): G and L are learned
// exactly as in satisficing Q-learning (updates (2)-(3) with v' from (6), tremble included;
// learner/gain_loss_update.h) and normalised to mu_A and mu_R, but exploration is a
// softmax on the margin mu_A - mu_R instead of uniform over the strongly satisficing set.
// The softmax is one of two, as in QLearner:
//   NormalizedSoftmax    the paper's: the greedy-probability softmax of the softmax
//                        Q-learner (learner/boltzmann.h), its temperature solved per state
//                        so the greedy margin(s) have probability params.greedy_probability
//   NormalizedBoltzmann  an alternative: Boltzmann at the fixed params.temperature
// The paper's "soft-max exploration on mu_A - mu_R" is read as the softmax it uses
// everywhere else in Section 4, so the ablation exploits with the same probability as the
// softmax Q-learner and differs from satisficing only in what it explores on.
// Test trials are greedy on mu_A - mu_R, ties broken uniformly at random.

#include <cstdint>

#include "core/rng.h"
#include "learner/algorithm.h"
#include "learner/boltzmann.h"
#include "learner/gain_loss_update.h"
#include "learner/learner_params.h"
#include "learner/satisficing_sets.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

class NormalizedSoftmaxLearner {
 public:
  // Allocates G = L = params.initial_value once. Throws std::invalid_argument for invalid
  // params or sizes, or when `exploration` is not NormalizedSoftmax or NormalizedBoltzmann.
  NormalizedSoftmaxLearner(std::uint32_t num_states, std::uint32_t num_actions, const LearnerParams& params,
                           Algorithm exploration = Algorithm::NormalizedSoftmax);

  void begin_epoch(std::uint64_t epoch);  // alpha_t and H_t, as SatisficingLearner

  // The softmax of `exploration()` on mu_A - mu_R (one rng draw).
  ActionId explore(StateId s, Rng& rng);

  // As SatisficingLearner::update.
  void update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal, Rng& rng);

  // Greedy on mu_A - mu_R, ties uniform (one rng draw only when there is a tie).
  ActionId test_action(StateId s, Rng& rng) const;

  // Number of actions whose behaviour probability is >= 0.01.
  std::uint32_t exploration_set_size(StateId s) const;
  ActionValues behaviour_probabilities(StateId s) const;

  // mu_A(a) - mu_R(a) for the actions of s.
  ActionValues margins(StateId s) const;

  Algorithm exploration() const { return exploration_; }
  const Tables& tables() const { return tables_; }
  Tables& tables() { return tables_; }
  const LearnerParams& params() const { return params_; }
  std::uint32_t num_states() const { return tables_.num_states(); }
  std::uint32_t num_actions() const { return tables_.num_actions(); }
  double alpha() const { return step_.alpha; }
  double tremble() const { return step_.tremble; }

 private:
  LearnerParams params_;
  Algorithm exploration_;
  GreedySoftmax softmax_;  // the Softmax rule at params_.greedy_probability
  Tables tables_;
  GainLossStep step_;  // alpha_t, H_t of the current epoch
};

}  // namespace satsim::learner
