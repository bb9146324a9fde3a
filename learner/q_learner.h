#pragma once
// Conventional Q-learning, the paper's baselines (Section 4.2):
//   Q(a, s) <- (1 - alpha) Q(a, s) + alpha (r + gamma max_v Q(v, s')),
// with no future value when s' is terminal. The exploration rule is one of
//   Softmax        Boltzmann with a per-state temperature solved so the greedy action(s)
//                  have total probability greedy_probability (0.925; see learner/boltzmann.h
//                  and learner/README.md for why this reading)
//   Boltzmann      Boltzmann at the fixed `temperature`
//   EpsilonGreedy  with probability epsilon a uniform action (any of them, the greedy one
//                  included), otherwise greedy
//   Greedy         pure exploitation ("Exp" in Section 4.2)
// where greedy always breaks ties uniformly at random. Test trials are greedy (Section 4).

#include <cstdint>

#include "core/rng.h"
#include "learner/algorithm.h"
#include "learner/boltzmann.h"
#include "learner/learner_params.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

class QLearner {
 public:
  // Allocates Q once (= params.q_initial_value). Throws std::invalid_argument for invalid
  // params or sizes, or when `exploration` is not one of the four Q-learning algorithms.
  QLearner(std::uint32_t num_states, std::uint32_t num_actions, const LearnerParams& params,
           Algorithm exploration);

  void begin_epoch(std::uint64_t epoch);  // alpha_t = params.alpha.at(epoch)

  // One action of the behaviour policy. Softmax and Boltzmann use one rng draw; greedy uses
  // one only to break a tie; epsilon-greedy one, plus one for the uniform action or a tie.
  ActionId explore(StateId s, Rng& rng);

  // The Q update above. rng is unused (the interface is shared with SatisficingLearner).
  void update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal, Rng& rng);

  // Greedy on Q, ties broken uniformly (one rng draw only when there is a tie).
  ActionId test_action(StateId s, Rng& rng) const;

  // Number of actions whose behaviour probability is >= 0.01.
  std::uint32_t exploration_set_size(StateId s) const;
  ActionValues behaviour_probabilities(StateId s) const;

  // Actions of s at the maximal Q value.
  ActionMask greedy_actions(StateId s) const;

  Algorithm exploration() const { return exploration_; }
  const Tables& tables() const { return tables_; }
  Tables& tables() { return tables_; }
  const LearnerParams& params() const { return params_; }
  std::uint32_t num_states() const { return tables_.num_states(); }
  std::uint32_t num_actions() const { return tables_.num_actions(); }
  double alpha() const { return alpha_; }

 private:
  LearnerParams params_;
  Algorithm exploration_;
  GreedySoftmax softmax_;  // the Softmax rule at params_.greedy_probability
  Tables tables_;
  double alpha_;
};

}  // namespace satsim::learner
