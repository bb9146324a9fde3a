#include "runner/stats/statistics.h"

#include <array>
#include <cmath>

namespace satsim::runner {

double student_t_975(std::size_t dof) {
  static constexpr std::array<double, 31> kTable = {
      0.0,    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
      2.074,  2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return 0.0;
  if (dof < kTable.size()) return kTable[dof];
  const double z = 1.959963984540054, v = static_cast<double>(dof);
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v);
}

SampleSummary summarize(std::span<const double> values) {
  SampleSummary s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.ci95 = student_t_975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

double steady_state(std::span<const double> curve, std::size_t points) {
  if (curve.empty()) return 0.0;
  const std::size_t n = points < curve.size() ? points : curve.size();
  double sum = 0.0;
  for (std::size_t i = curve.size() - n; i < curve.size(); ++i) sum += curve[i];
  return sum / static_cast<double>(n);
}

std::optional<std::size_t> convergence_index(std::span<const std::span<const double>> curves,
                                             std::span<const double> steady, std::size_t window,
                                             double tolerance) {
  if (curves.empty() || window == 0) return std::nullopt;
  const std::size_t length = curves[0].size();
  for (std::size_t i = window - 1; i < length; ++i) {
    bool all_within = true;
    for (std::size_t c = 0; c < curves.size() && all_within; ++c) {
      double sum = 0.0;
      for (std::size_t j = i + 1 - window; j <= i; ++j) sum += curves[c][j];
      const double m = sum / static_cast<double>(window);
      all_within = std::fabs(m - steady[c]) <= tolerance * std::fabs(steady[c]);
    }
    if (all_within) return i;
  }
  return std::nullopt;
}

}  // namespace satsim::runner
