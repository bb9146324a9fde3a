#pragma once
// The decision rules of satisficing Q-learning (Sections 3.1, 3.2, 3.5, 3.7 and 5.2) as
// pure functions of one state's values. They run in the learner's hot step, so they are
// inline, allocate nothing and use no randomness.
//
// Definitions (also in learner/README.md):
// - Normalisation (4)-(5): mu(a) = x(a) / sum_b x(b). If the sum is 0 (every value is 0:
//   nothing learned, or everything flushed to 0) mu(a) = 1/n for every action: with no
//   evidence no action is more acceptable (or rejectable) than another.
// - Satisficing set: S = {a : mu_A(a) >= q * mu_R(a)}. For q <= 1 it is never empty
//   (both mu sum to 1, so some a has mu_A(a) >= mu_R(a)). For q > 1 it can be; then S is
//   every action, and the strongly satisficing set below is the non-dominated front.
// - Dominance: b dominates a iff mu_A(b) >= mu_A(a) and mu_R(b) <= mu_R(a), with at least
//   one of the two strict. Actions with equal (mu_A, mu_R) do not dominate each other, so
//   exact ties stay in the set together. Dominance is irreflexive and transitive, so every
//   non-empty set has non-dominated members.
// - Strongly satisficing set (1): members of S not dominated by any member of S. For
//   q >= 0 anything dominating a member of S is itself in S, so "not dominated by any
//   action" gives the same set.
// - future_action (6): argmax over the strongly satisficing set of mu_A - mu_R; ties go to
//   the lowest action index. (With q = 1 this is also the argmax over all actions.)
// - preferred_or_most_acceptable (5.2): `preferred` if strongly satisficing; otherwise the
//   satisficing action with the largest mu_A, ties to the smaller mu_R, then the lowest
//   index (so the choice is itself non-dominated).

#include <bit>
#include <cassert>
#include <span>

#include "learner/types.h"

namespace satsim::learner {

// Acceptability and rejectability of one action.
struct AttributePair {
  double mu_A = 0.0;
  double mu_R = 0.0;
};

// (4)/(5): row / sum(row); uniform 1/n when the sum is 0. Row values are >= 0, size <= kMaxActions.
inline ActionValues normalise(std::span<const double> row) {
  assert(!row.empty() && row.size() <= kMaxActions);
  ActionValues mu{};
  double sum = 0.0;
  for (double x : row) sum += x;
  if (sum > 0.0) {
    for (std::size_t a = 0; a < row.size(); ++a) mu[a] = row[a] / sum;
  } else {
    const double uniform = 1.0 / static_cast<double>(row.size());
    for (std::size_t a = 0; a < row.size(); ++a) mu[a] = uniform;
  }
  return mu;
}

// True when b dominates a (see the definition above); false for equal pairs.
constexpr bool dominates(AttributePair b, AttributePair a) {
  return b.mu_A >= a.mu_A && b.mu_R <= a.mu_R && (b.mu_A > a.mu_A || b.mu_R < a.mu_R);
}

// S = {a : mu_A(a) >= q mu_R(a)}; every action when that is empty. muA and muR have equal size.
inline ActionMask satisficing_set(std::span<const double> muA, std::span<const double> muR, double q) {
  assert(muA.size() == muR.size() && muA.size() <= kMaxActions);
  ActionMask s = 0;
  for (std::size_t a = 0; a < muA.size(); ++a)
    if (muA[a] >= q * muR[a]) s |= ActionMask{1} << a;
  return s != 0 ? s : all_actions(static_cast<std::uint32_t>(muA.size()));
}

// The members of `candidates` not dominated by another member of `candidates`.
inline ActionMask non_dominated(std::span<const double> muA, std::span<const double> muR,
                                ActionMask candidates) {
  ActionMask result = 0;
  for (std::size_t a = 0; a < muA.size(); ++a) {
    if (!contains(candidates, static_cast<ActionId>(a))) continue;
    bool dominated = false;
    for (std::size_t b = 0; b < muA.size() && !dominated; ++b)
      dominated = contains(candidates, static_cast<ActionId>(b)) &&
                  dominates({muA[b], muR[b]}, {muA[a], muR[a]});
    if (!dominated) result |= ActionMask{1} << a;
  }
  return result;
}

// (1): the non-dominated members of the satisficing set. Never empty.
inline ActionMask strongly_satisficing_set(std::span<const double> muA, std::span<const double> muR,
                                           double q) {
  return non_dominated(muA, muR, satisficing_set(muA, muR, q));
}

// The member of `set` (non-empty) with the largest mu_A - mu_R, ties to the lowest index.
inline ActionId best_margin_member(std::span<const double> muA, std::span<const double> muR, ActionMask set) {
  ActionId best = static_cast<ActionId>(std::countr_zero(set));
  double best_margin = muA[best] - muR[best];
  for (std::size_t a = best + 1u; a < muA.size(); ++a) {
    if (!contains(set, static_cast<ActionId>(a))) continue;
    const double margin = muA[a] - muR[a];
    if (margin > best_margin) {
      best = static_cast<ActionId>(a);
      best_margin = margin;
    }
  }
  return best;
}

// (6): argmax of mu_A - mu_R over the strongly satisficing set, ties to the lowest index.
inline ActionId future_action(std::span<const double> muA, std::span<const double> muR, double q) {
  return best_margin_member(muA, muR, strongly_satisficing_set(muA, muR, q));
}

// Section 5.2: `preferred` (e.g. "no force") if it is strongly satisficing, otherwise the
// satisficing action of maximal mu_A (ties: smaller mu_R, then lower index).
inline ActionId preferred_or_most_acceptable(std::span<const double> muA, std::span<const double> muR,
                                             double q, ActionId preferred) {
  assert(preferred < muA.size());
  const ActionMask s = satisficing_set(muA, muR, q);
  if (contains(non_dominated(muA, muR, s), preferred)) return preferred;
  ActionId best = static_cast<ActionId>(std::countr_zero(s));
  for (std::size_t a = best + 1u; a < muA.size(); ++a) {
    if (!contains(s, static_cast<ActionId>(a))) continue;
    if (muA[a] > muA[best] || (muA[a] == muA[best] && muR[a] < muR[best])) best = static_cast<ActionId>(a);
  }
  return best;
}

}  // namespace satsim::learner
