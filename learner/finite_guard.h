#pragma once
// A guard on learned values: after a learner updates (state, action), the entries it
// wrote must be finite: Q(s, a), or G(s, a) and the row L(s, ·) (the tremble adds to every
// action's L in s). A NaN reward, or rewards large
// enough that the discounted target overflows, would otherwise spread through the
// bootstrap into every state, and μA/μR or greedy comparisons on NaN choose arbitrarily —
// the run would finish and report numbers that mean nothing. The check costs one or two
// well-predicted compares per update.
//
//   learner.update(s, a, r, s2, terminal, rng);
//   check_finite_update(learner.tables(), s, a, [&] { return "epoch " + std::to_string(t); });
//
// throws NumericalError("epoch 17", "table G at state 12, action 3 is inf"); callers up
// the stack add the learner and world with NumericalError::within.

#include <cmath>
#include <optional>
#include <string>

#include "core/numerical_error.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

struct NonFiniteEntry {
  const char* table = "";  // "G", "L" or "Q"
  StateId state = 0;
  ActionId action = 0;
  double value = 0.0;
};

// The first non-finite entry an update of (s, a) wrote — Q(s, a); or G(s, a), then L(s, a),
// then the rest of L's row in action order — or nothing. s and a must be in range.
inline std::optional<NonFiniteEntry> non_finite_entry(const Tables& t, StateId s, ActionId a) {
  if (t.kind() == TableKind::Q) {
    if (!std::isfinite(t.q(s, a))) [[unlikely]] return NonFiniteEntry{"Q", s, a, t.q(s, a)};
    return std::nullopt;
  }
  if (!std::isfinite(t.g(s, a))) [[unlikely]] return NonFiniteEntry{"G", s, a, t.g(s, a)};
  if (!std::isfinite(t.l(s, a))) [[unlikely]] return NonFiniteEntry{"L", s, a, t.l(s, a)};
  for (ActionId b = 0; b < t.num_actions(); ++b)
    if (!std::isfinite(t.l(s, b))) [[unlikely]] return NonFiniteEntry{"L", s, b, t.l(s, b)};
  return std::nullopt;
}

// "table G at state 12, action 3 is inf"
inline std::string describe(const NonFiniteEntry& e) {
  return std::string("table ") + e.table + " at state " + std::to_string(e.state) + ", action " +
         std::to_string(e.action) + " is " + value_text(e.value);
}

// Throws NumericalError(where(), describe(entry)) if (s, a) holds a non-finite entry.
// `where` (returning std::string) is called only then, so naming the epoch costs nothing
// on the normal path.
template <class Where>
void check_finite_update(const Tables& t, StateId s, ActionId a, Where&& where) {
  if (const auto bad = non_finite_entry(t, s, a)) [[unlikely]]
    throw NumericalError(where(), describe(*bad));
}

}  // namespace satsim::learner
