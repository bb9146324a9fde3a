#pragma once
// The 95 % Wilson score interval of a proportion: unlike p ± 1.96 sqrt(p(1-p)/n) it stays
// inside 0..1 and is not zero-width when every trial succeeded (or none did).

#include <algorithm>
#include <cmath>
#include <utility>

namespace satsim::runner {

// {low, high} for a proportion p observed over n trials; {0, 1} when n is 0.
inline std::pair<double, double> wilson_interval_95(double p, double n) {
  if (!(n > 0.0)) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;  // two-sided 95 % normal quantile
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace satsim::runner
