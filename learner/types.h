#pragma once
// Vocabulary shared by every learner: state and action ids, action sets as bitmasks,
// and the flush-to-zero rule that keeps tables out of subnormal numbers.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>

namespace satsim::learner {

using StateId = std::uint32_t;
using ActionId = std::uint32_t;

// Action sets are bitmasks: bit a is set when action a is a member.
using ActionMask = std::uint32_t;
inline constexpr std::uint32_t kMaxActions = 8;

// Per-action values of one state (mu_A, mu_R, probabilities); entries at and beyond
// the state's action count are zero.
using ActionValues = std::array<double, kMaxActions>;

// The mask with actions 0 .. n-1, n <= kMaxActions.
constexpr ActionMask all_actions(std::uint32_t n) { return (ActionMask{1} << n) - 1u; }

constexpr bool contains(ActionMask mask, ActionId a) { return ((mask >> a) & 1u) != 0u; }

// Number of members. A SWAR bit count rather than std::popcount, which without -mpopcnt
// (the baseline x86-64 target) becomes a libgcc call in the hot step.
constexpr std::uint32_t set_size(ActionMask mask) {
  std::uint32_t x = mask - ((mask >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  x = (x + (x >> 4)) & 0x0F0F0F0Fu;
  return (x * 0x01010101u) >> 24;
}

// The k-th member (0-based, in increasing action order) of a mask with more than k members.
constexpr ActionId nth_member(ActionMask mask, std::uint32_t k) {
  for (; k > 0; --k) mask &= mask - 1u;  // drop the lowest member k times
  return static_cast<ActionId>(std::countr_zero(mask));
}

// The largest value of a row (non-empty, no NaN). On a 4-entry row (the gridworld's) it is
// a pairwise reduction, whose two levels of max are half the dependent chain of a running
// maximum; the value is the same either way, as max is exact and both keep the leftmost of
// equal entries (so even the sign of a zero is the same).
inline double row_max(std::span<const double> row) {
  if (row.size() == 4) return std::max(std::max(row[0], row[1]), std::max(row[2], row[3]));
  double best = row[0];
  for (std::size_t a = 1; a < row.size(); ++a) best = std::max(best, row[a]);
  return best;
}

// Values below this magnitude are stored as exactly 0. Without it, L decays
// geometrically toward 0 in states that never see a penalty, and a tremble scale
// decayed as H * 0.999^t reaches subnormals, where every operation is many times
// slower (on x86 a subnormal operand takes a microcode assist). 1e-250 is far above
// DBL_MIN (2.2e-308), so a flushed-in value times alpha, gamma or a probability is
// still a normal number, and far below any value with meaning for rewards of magnitude ~1.
inline constexpr double kFlushToZeroBelow = 1e-250;

constexpr double flush_tiny(double v) { return (v < kFlushToZeroBelow && v > -kFlushToZeroBelow) ? 0.0 : v; }

}  // namespace satsim::learner
