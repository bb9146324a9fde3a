#include "render/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace satsim::render {

double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * mag) return m * mag;
  }
  return 10.0 * mag;
}

std::vector<double> tick_values(double lo, double hi, double step) {
  std::vector<double> ticks;
  if (!(step > 0.0) || !(hi >= lo)) return ticks;
  // Multiples counted as integers, so a long axis does not drift by adding steps.
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) ticks.push_back(k == 0.0 ? 0.0 : k * step);
  return ticks;
}

std::string tick_label(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0.0" label
  char buf[64];
  std::snprintf(buf, sizeof buf, step < 0.1 ? "%.2f" : (step < 1 ? "%.1f" : "%.0f"), value);
  return buf;
}

}  // namespace satsim::render
