#pragma once
// The learned values of a tabular learner: the changing state, apart from LearnerParams.
//
// Satisficing and normalized-softmax learners keep G (gain, rewards only) and L (loss,
// penalties only); Q-learners keep Q. Each table is one flat row-major array of
// num_states x num_actions doubles: the value of action a in state s is at s * num_actions + a.

#include <cstdint>
#include <span>
#include <vector>

#include "learner/algorithm.h"
#include "learner/types.h"

namespace satsim::learner {

enum class TableKind {
  GainLoss,  // G and L (Satisficing, NormalizedSoftmax)
  Q,         // Q (the Q-learning baselines)
};

TableKind table_kind(Algorithm algorithm);

class Tables {
 public:
  Tables() = default;
  // All values of the kind's tables set to initial_value. Throws std::invalid_argument
  // unless num_states >= 1 and 1 <= num_actions <= kMaxActions.
  Tables(std::uint32_t num_states, std::uint32_t num_actions, TableKind kind, double initial_value);

  std::uint32_t num_states() const { return num_states_; }
  std::uint32_t num_actions() const { return num_actions_; }
  TableKind kind() const { return kind_; }

  // Element access; s < num_states, a < num_actions (unchecked). G/L only for GainLoss
  // tables, Q only for Q tables.
  double g(StateId s, ActionId a) const { return g_[index(s, a)]; }
  double l(StateId s, ActionId a) const { return l_[index(s, a)]; }
  double q(StateId s, ActionId a) const { return q_[index(s, a)]; }
  double& g(StateId s, ActionId a) { return g_[index(s, a)]; }
  double& l(StateId s, ActionId a) { return l_[index(s, a)]; }
  double& q(StateId s, ActionId a) { return q_[index(s, a)]; }

  // One state's row (num_actions values).
  std::span<const double> g_row(StateId s) const { return {g_.data() + index(s, 0), num_actions_}; }
  std::span<const double> l_row(StateId s) const { return {l_.data() + index(s, 0), num_actions_}; }
  std::span<const double> q_row(StateId s) const { return {q_.data() + index(s, 0), num_actions_}; }
  std::span<double> g_row(StateId s) { return {g_.data() + index(s, 0), num_actions_}; }
  std::span<double> l_row(StateId s) { return {l_.data() + index(s, 0), num_actions_}; }
  std::span<double> q_row(StateId s) { return {q_.data() + index(s, 0), num_actions_}; }

  // Whole tables (empty when the kind does not have them).
  std::span<const double> g_values() const { return g_; }
  std::span<const double> l_values() const { return l_; }
  std::span<const double> q_values() const { return q_; }
  std::span<double> g_values() { return g_; }
  std::span<double> l_values() { return l_; }
  std::span<double> q_values() { return q_; }

  // Exact equality of shape, kind and every value (for determinism tests).
  friend bool operator==(const Tables&, const Tables&) = default;

 private:
  std::size_t index(StateId s, ActionId a) const {
    return static_cast<std::size_t>(s) * num_actions_ + a;
  }

  std::uint32_t num_states_ = 0;
  std::uint32_t num_actions_ = 0;
  TableKind kind_ = TableKind::GainLoss;
  std::vector<double> g_, l_, q_;
};

}  // namespace satsim::learner
