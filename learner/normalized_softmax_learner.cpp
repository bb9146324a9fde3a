#include "learner/normalized_softmax_learner.h"

#include <stdexcept>
#include <string>

#include "learner/boltzmann.h"

namespace satsim::learner {
namespace {

constexpr double kExplorationSetThreshold = 0.01;

Algorithm checked_exploration(Algorithm exploration) {
  if (exploration != Algorithm::NormalizedSoftmax && exploration != Algorithm::NormalizedBoltzmann)
    throw std::invalid_argument(
        "NormalizedSoftmaxLearner: exploration must be normalized_softmax or normalized_boltzmann, got " +
        std::string(algorithm_name(exploration)));
  return exploration;
}

}  // namespace

NormalizedSoftmaxLearner::NormalizedSoftmaxLearner(std::uint32_t num_states, std::uint32_t num_actions,
                                                   const LearnerParams& params, Algorithm exploration)
    : params_(validated(params)),
      exploration_(checked_exploration(exploration)),
      softmax_(params_.greedy_probability),
      tables_(gain_loss_tables(num_states, num_actions, params_)),
      step_(gain_loss_step(params_, 0)) {}

void NormalizedSoftmaxLearner::begin_epoch(std::uint64_t epoch) { step_ = gain_loss_step(params_, epoch); }

ActionValues NormalizedSoftmaxLearner::margins(StateId s) const {
  const ActionValues muA = normalise(tables_.g_row(s)), muR = normalise(tables_.l_row(s));
  ActionValues m{};
  for (ActionId a = 0; a < num_actions(); ++a) m[a] = muA[a] - muR[a];
  return m;
}

ActionId NormalizedSoftmaxLearner::explore(StateId s, Rng& rng) {
  const ActionValues m = margins(s);
  const std::span<const double> row{m.data(), num_actions()};
  if (exploration_ == Algorithm::NormalizedBoltzmann) return sample_boltzmann(row, params_.temperature, rng);
  return softmax_.sample(row, rng);
}

void NormalizedSoftmaxLearner::update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal,
                                      Rng& rng) {
  update_gain_loss(tables_, step_, s, a, reward, next, next_is_terminal, rng);
}

ActionId NormalizedSoftmaxLearner::test_action(StateId s, Rng& rng) const {
  const ActionValues m = margins(s);
  double best = m[0];
  for (ActionId a = 1; a < num_actions(); ++a) best = m[a] > best ? m[a] : best;
  ActionMask ties = 0;
  for (ActionId a = 0; a < num_actions(); ++a)
    if (m[a] == best) ties |= ActionMask{1} << a;
  const std::uint32_t k = set_size(ties);
  return nth_member(ties, k > 1 ? rng.below(k) : 0u);
}

ActionValues NormalizedSoftmaxLearner::behaviour_probabilities(StateId s) const {
  const ActionValues m = margins(s);
  const std::span<const double> row{m.data(), num_actions()};
  if (exploration_ == Algorithm::NormalizedBoltzmann) return boltzmann_probabilities(row, params_.temperature);
  return softmax_.probabilities(row);
}

std::uint32_t NormalizedSoftmaxLearner::exploration_set_size(StateId s) const {
  return count_at_least(behaviour_probabilities(s), num_actions(), kExplorationSetThreshold);
}

}  // namespace satsim::learner
