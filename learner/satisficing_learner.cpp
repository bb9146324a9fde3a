#include "learner/satisficing_learner.h"

#include <algorithm>
#include <limits>

namespace satsim::learner {
namespace {

// Uniform draw from a non-empty set.
ActionId pick(ActionMask set, Rng& rng) { return nth_member(set, rng.below(set_size(set))); }

}  // namespace

SatisficingLearner::SatisficingLearner(std::uint32_t num_states, std::uint32_t num_actions,
                                       const LearnerParams& params)
    : params_(validated(params)),
      tables_(gain_loss_tables(num_states, num_actions, params_)),
      step_(gain_loss_step(params_, 0)) {}

void SatisficingLearner::begin_epoch(std::uint64_t epoch) { step_ = gain_loss_step(params_, epoch); }

ActionMask SatisficingLearner::satisficing(StateId s) const {
  const ActionValues muA = mu_A(s), muR = mu_R(s);
  const std::size_t n = num_actions();
  return satisficing_set({muA.data(), n}, {muR.data(), n}, params_.caution_q);
}

ActionMask SatisficingLearner::strongly_satisficing(StateId s) const {
  const ActionValues muA = mu_A(s), muR = mu_R(s);
  const std::size_t n = num_actions();
  return strongly_satisficing_set({muA.data(), n}, {muR.data(), n}, params_.caution_q);
}

ActionId SatisficingLearner::explore(StateId s, Rng& rng) {
  return pick(s == cached_state_ ? cached_set_ : strongly_satisficing(s), rng);
}

ActionId SatisficingLearner::test_action(StateId s, Rng& rng) const { return pick(strongly_satisficing(s), rng); }

ActionId SatisficingLearner::largest_margin_action(StateId s, Rng& rng) const {
  const ActionValues muA = mu_A(s), muR = mu_R(s);
  const std::size_t n = num_actions();
  const ActionMask set = strongly_satisficing_set({muA.data(), n}, {muR.data(), n}, params_.caution_q);
  double best = -std::numeric_limits<double>::infinity();
  for (ActionId a = 0; a < n; ++a)
    if (contains(set, a)) best = std::max(best, muA[a] - muR[a]);
  ActionMask top = 0;
  for (ActionId a = 0; a < n; ++a)
    if (contains(set, a) && muA[a] - muR[a] == best) top |= ActionMask{1} << a;
  return pick(top, rng);
}

ActionId SatisficingLearner::preferred_action(StateId s, ActionId preferred) const {
  const ActionValues muA = mu_A(s), muR = mu_R(s);
  const std::size_t n = num_actions();
  return preferred_or_most_acceptable({muA.data(), n}, {muR.data(), n}, params_.caution_q, preferred);
}

ActionValues SatisficingLearner::behaviour_probabilities(StateId s) const {
  const ActionMask ss = strongly_satisficing(s);
  const double share = 1.0 / static_cast<double>(set_size(ss));
  ActionValues p{};
  for (ActionId a = 0; a < num_actions(); ++a) p[a] = contains(ss, a) ? share : 0.0;
  return p;
}

void SatisficingLearner::update(StateId s, ActionId a, double reward, StateId next, bool next_is_terminal,
                                Rng& rng) {
  const ActionMask next_set = update_gain_loss(tables_, step_, s, a, reward, next, next_is_terminal, rng);
  const bool next_row_unchanged = !next_is_terminal && next != s;
  cached_state_ = next_row_unchanged ? next : kNoState;
  cached_set_ = next_set;
}

}  // namespace satsim::learner
