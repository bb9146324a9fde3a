#include "learner/policy.h"

#include "learner/satisficing_sets.h"

namespace satsim::learner {

std::uint32_t StatePolicy::states_not_choosing(ActionId a) const {
  std::uint32_t n = 0;
  for (ActionId x : actions_) n += x != a ? 1u : 0u;
  return n;
}

StatePolicy preferred_or_most_acceptable_policy(const Tables& tables, double caution_q, ActionId preferred) {
  std::vector<ActionId> actions(tables.num_states());
  const std::size_t n = tables.num_actions();
  for (StateId s = 0; s < tables.num_states(); ++s) {
    const ActionValues muA = normalise(tables.g_row(s));
    const ActionValues muR = normalise(tables.l_row(s));
    actions[s] = preferred_or_most_acceptable({muA.data(), n}, {muR.data(), n}, caution_q, preferred);
  }
  return StatePolicy(std::move(actions));
}

std::uint64_t TryEveryActionFirst::visits(StateId s) const {
  std::uint64_t n = 0;
  for (ActionId a = 0; a < actions_; ++a) n += tries(s, a);
  return n;
}

std::uint32_t TryEveryActionFirst::actions_tried(StateId s) const {
  std::uint32_t n = 0;
  for (ActionId a = 0; a < actions_; ++a) n += tries(s, a) > 0 ? 1u : 0u;
  return n;
}

}  // namespace satsim::learner
