#include "learner/tables.h"

#include <stdexcept>
#include <string>

namespace satsim::learner {

TableKind table_kind(Algorithm algorithm) {
  return is_q_learning(algorithm) ? TableKind::Q : TableKind::GainLoss;
}

Tables::Tables(std::uint32_t num_states, std::uint32_t num_actions, TableKind kind, double initial_value)
    : num_states_(num_states), num_actions_(num_actions), kind_(kind) {
  if (num_states == 0) throw std::invalid_argument("Tables: num_states must be >= 1");
  if (num_actions == 0 || num_actions > kMaxActions)
    throw std::invalid_argument("Tables: num_actions must be in [1, " + std::to_string(kMaxActions) +
                                "], got " + std::to_string(num_actions));
  const std::size_t n = static_cast<std::size_t>(num_states) * num_actions;
  if (kind == TableKind::GainLoss) {
    g_.assign(n, initial_value);
    l_.assign(n, initial_value);
  } else {
    q_.assign(n, initial_value);
  }
}

}  // namespace satsim::learner
