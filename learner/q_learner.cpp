#include "learner/q_learner.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "learner/boltzmann.h"

namespace satsim::learner {
namespace {

Algorithm checked_exploration(Algorithm exploration) {
  if (!is_q_learning(exploration))
    throw std::invalid_argument("QLearner: exploration must be softmax, boltzmann, epsilon_greedy or greedy, got " +
                                std::string(algorithm_name(exploration)));
  return exploration;
}

// Below this, a behaviour probability does not count towards the exploration set.
constexpr double kExplorationSetThreshold = 0.01;

}  // namespace

QLearner::QLearner(std::uint32_t num_states, std::uint32_t num_actions, const LearnerParams& params,
                   Algorithm exploration)
    : params_(validated(params)),
      exploration_(checked_exploration(exploration)),
      softmax_(params_.greedy_probability),
      tables_(num_states, num_actions, TableKind::Q, params_.q_initial_value),
      alpha_(params_.alpha.at(0)) {}

void QLearner::begin_epoch(std::uint64_t epoch) { alpha_ = params_.alpha.at(epoch); }

ActionMask QLearner::greedy_actions(StateId s) const {
  const auto row = tables_.q_row(s);
  const double best = row_max(row);
  ActionMask mask = 0;
  for (std::size_t a = 0; a < row.size(); ++a)  // branch-free: ties are data-dependent
    mask |= static_cast<ActionMask>(row[a] == best) << a;
  return mask;
}

ActionId QLearner::test_action(StateId s, Rng& rng) const {
  const ActionMask greedy = greedy_actions(s);
  const std::uint32_t ties = set_size(greedy);
  return nth_member(greedy, ties > 1 ? rng.below(ties) : 0u);
}

ActionId QLearner::explore(StateId s, Rng& rng) {
  switch (exploration_) {
    case Algorithm::Softmax:
      return softmax_.sample(tables_.q_row(s), rng);
    case Algorithm::Boltzmann:
      return sample_boltzmann(tables_.q_row(s), params_.temperature, rng);
    case Algorithm::EpsilonGreedy:
      if (rng.bernoulli(params_.epsilon)) return rng.below(num_actions());
      return test_action(s, rng);
    default:  // Greedy: the constructor admits nothing else
      return test_action(s, rng);
  }
}

void QLearner::update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal, Rng&) {
  double future = 0.0;
  if (!next_is_terminal) {
    const auto row = tables_.q_row(next);
    future = row_max(row);
  }
  double& q = tables_.q(s, a);
  q = flush_tiny((1.0 - alpha_) * q + alpha_ * (reward + params_.gamma * future));
}

ActionValues QLearner::behaviour_probabilities(StateId s) const {
  const std::uint32_t n = num_actions();
  switch (exploration_) {
    case Algorithm::Softmax:
      return softmax_.probabilities(tables_.q_row(s));
    case Algorithm::Boltzmann:
      return boltzmann_probabilities(tables_.q_row(s), params_.temperature);
    default: {
      const ActionMask greedy = greedy_actions(s);
      const double uniform = exploration_ == Algorithm::EpsilonGreedy ? params_.epsilon / n : 0.0;
      const double greedy_share = (1.0 - (exploration_ == Algorithm::EpsilonGreedy ? params_.epsilon : 0.0)) /
                                  static_cast<double>(set_size(greedy));
      ActionValues p{};
      for (ActionId a = 0; a < n; ++a) p[a] = uniform + (contains(greedy, a) ? greedy_share : 0.0);
      return p;
    }
  }
}

std::uint32_t QLearner::exploration_set_size(StateId s) const {
  return count_at_least(behaviour_probabilities(s), num_actions(), kExplorationSetThreshold);
}

}  // namespace satsim::learner
