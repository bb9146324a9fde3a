#pragma once
// Statistics across learners and test points (Section 4.3): summary of a sample,
// the steady state of a learning curve and its convergence epoch.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace satsim::runner {

struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;     // sample standard deviation (n - 1); 0 for n < 2
  double ci95 = 0.0;   // half-width of the 95 % interval of the mean: t(0.975, n-1) * sd / sqrt(n)
};

// Summation is in index order, so the result is the same whatever produced the sample.
SampleSummary summarize(std::span<const double> values);

// Two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom (exact table
// up to 30, then the Cornish–Fisher expansion; within 1e-3 of the true value).
double student_t_975(std::size_t dof);

// Mean of the last `points` values (all of them when fewer): the steady state.
double steady_state(std::span<const double> curve, std::size_t points);

// Index of the first test point i (i >= window - 1) at which the running mean of the
// `window` points ending at i is within `tolerance` (a fraction) of the steady state
// for every curve given: |m - s| <= tolerance * |s|. nullopt when never. A steady
// state of exactly 0 therefore needs a running mean of exactly 0.
std::optional<std::size_t> convergence_index(std::span<const std::span<const double>> curves,
                                             std::span<const double> steady, std::size_t window,
                                             double tolerance);

}  // namespace satsim::runner
