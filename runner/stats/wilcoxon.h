#pragma once
// Wilcoxon's signed-rank test for paired samples (two-sided), used across test subjects
// for haptic vs passive (Section 5.2 reports one figure per subject pair).
//
// Differences d_i = x_i - y_i; zero differences are dropped (Wilcoxon's convention), the
// rest ranked by |d| with tied magnitudes given their mean rank. W+ is the sum of the
// ranks of positive differences. With n <= kWilcoxonExactMax non-zero differences the
// p-value is exact: the permutation distribution of W+ over all 2^n sign assignments of
// the (mid)ranks, counted by dynamic programming on doubled ranks (integers even with
// ties). Above that, the normal approximation with the tie correction of the variance
// and a continuity correction of 0.5: z = (|W+ - n(n+1)/4| - 0.5) / sd.

#include <cstddef>
#include <span>

namespace satsim::runner {

inline constexpr std::size_t kWilcoxonExactMax = 25;

struct WilcoxonResult {
  std::size_t n = 0;        // non-zero differences
  double w_plus = 0.0;      // rank sum of x > y
  double w_minus = 0.0;     // rank sum of x < y
  double p_two_sided = 1.0; // 1 when n = 0
  bool exact = true;        // exact distribution (n <= kWilcoxonExactMax) or normal approximation
};

// x and y have equal sizes (std::invalid_argument otherwise).
WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y);

}  // namespace satsim::runner
