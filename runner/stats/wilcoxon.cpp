#include "runner/stats/wilcoxon.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace satsim::runner {

WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("wilcoxon_signed_rank: samples differ in size");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] != y[i]) d.push_back(x[i] - y[i]);
  WilcoxonResult r;
  r.n = d.size();
  if (r.n == 0) return r;
  std::vector<std::size_t> order(r.n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  // Doubled mid-ranks: a tie group spanning ranks i+1..j gets (i+1+j), an integer.
  std::vector<long> rank2(r.n);
  double tie_term = 0.0;  // sum of t^3 - t over tie groups
  for (std::size_t i = 0; i < r.n;) {
    std::size_t j = i;
    while (j + 1 < r.n && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
    const long doubled = static_cast<long>(i + 1 + j + 1);
    for (std::size_t k = i; k <= j; ++k) rank2[order[k]] = doubled;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  long w2_plus = 0, total2 = 0;
  for (std::size_t i = 0; i < r.n; ++i) {
    total2 += rank2[i];
    if (d[i] > 0) w2_plus += rank2[i];
  }
  r.w_plus = static_cast<double>(w2_plus) / 2.0;
  r.w_minus = static_cast<double>(total2 - w2_plus) / 2.0;
  const double n = static_cast<double>(r.n);
  if (r.n <= kWilcoxonExactMax) {
    // count[w] = number of sign assignments with doubled W+ = w (doubles: up to 2^25, exact).
    std::vector<double> count(static_cast<std::size_t>(total2) + 1, 0.0);
    count[0] = 1.0;
    long reach = 0;
    for (long rk : rank2) {
      for (long w = reach; w >= 0; --w)
        if (count[static_cast<std::size_t>(w)] != 0.0) count[static_cast<std::size_t>(w + rk)] += count[static_cast<std::size_t>(w)];
      reach += rk;
    }
    double below = 0.0, above = 0.0;
    for (long w = 0; w <= total2; ++w) {
      if (w <= w2_plus) below += count[static_cast<std::size_t>(w)];
      if (w >= w2_plus) above += count[static_cast<std::size_t>(w)];
    }
    const double all = std::ldexp(1.0, static_cast<int>(r.n));
    r.p_two_sided = std::min(1.0, 2.0 * std::min(below, above) / all);
    r.exact = true;
  } else {
    const double mean = n * (n + 1.0) / 4.0;
    const double var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
    const double z = std::max(0.0, std::fabs(r.w_plus - mean) - 0.5) / std::sqrt(var);
    r.p_two_sided = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
    r.exact = false;
  }
  return r;
}

}  // namespace satsim::runner
