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
#include <span>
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

// The first non-finite entry an update of (s, a) wrote — Q(s, a); or G(s, a), then the row
// L(s, ·) in action order — or nothing. s and a must be in range.
inline std::optional<NonFiniteEntry> non_finite_entry(const Tables& t, StateId s, ActionId a) {
  if (t.kind() == TableKind::Q) {
    if (std::isfinite(t.q(s, a))) [[likely]] return std::nullopt;
    return NonFiniteEntry{"Q", s, a, t.q(s, a)};
  }
  // One branch on the normal path: the tests are combined without short-circuiting.
  const std::span<const double> l = t.l_row(s);
  bool all_finite = std::isfinite(t.g(s, a));
  for (double v : l) all_finite &= std::isfinite(v);
  if (all_finite) [[likely]] return std::nullopt;
  if (!std::isfinite(t.g(s, a))) return NonFiniteEntry{"G", s, a, t.g(s, a)};
  for (ActionId b = 0; b < t.num_actions(); ++b)
    if (!std::isfinite(l[b])) return NonFiniteEntry{"L", s, b, l[b]};
  return std::nullopt;
}

// "table G at state 12, action 3 is inf"
inline std::string describe(const NonFiniteEntry& e) {
  return std::string("table ") + e.table + " at state " + std::to_string(e.state) + ", action " +
         std::to_string(e.action) + " is " + value_text(e.value);
}

// Out of line and cold, so the hot loop around a check keeps its inlining and registers.
template <class Where>
[[gnu::cold, gnu::noinline]] void throw_non_finite(const NonFiniteEntry& e, Where& where) {
  throw NumericalError(where(), describe(e));
}

// Throws NumericalError(where(), describe(entry)) if (s, a) holds a non-finite entry.
// `where` (returning std::string) is called only then, so naming the epoch costs nothing
// on the normal path.
template <class Where>
void check_finite_update(const Tables& t, StateId s, ActionId a, Where&& where) {
  if (const auto bad = non_finite_entry(t, s, a)) [[unlikely]]
    throw_non_finite(*bad, where);
}

// The same check one step late: armed after an update, run after the next explore (and
// once more when the epoch ends). Reading the entries at once makes the loop wait for the
// update's result — measured +40 % on a bare satisficing step (bench/learner_bench.cpp);
// by the next explore it is there and the check costs a few percent. Only for an update
// whose row the next explore does not read (next state != state): explore on a NaN row
// is not defined behaviour to rely on, so a self-loop is checked at once.
//
//   agent.explore(...); deferred.check(tables, where); ... agent.update(s, a, ...);
//   deferred.arm(s, a);  ...  after the epoch's last step: deferred.check(tables, where);
class DeferredFiniteCheck {
 public:
  void arm(StateId s, ActionId a) {
    s_ = s;
    a_ = a;
    armed_ = true;
  }
  template <class Where>
  void check(const Tables& t, Where&& where) {
    if (!armed_) return;
    armed_ = false;
    check_finite_update(t, s_, a_, where);
  }

 private:
  StateId s_ = 0;
  ActionId a_ = 0;
  bool armed_ = false;
};

}  // namespace satsim::learner
