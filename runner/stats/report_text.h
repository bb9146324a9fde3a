#pragma once
// Text helpers shared by the sweep tables (results.csv, report.md) of both modes, so
// that a gridworld and a car-following report round numbers the same way (CSV quoting:
// csv_field of core/csv.h).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace satsim::runner {

// A number in a report table, fixed-point with `significant` significant digits and
// trailing zeros dropped, as %g prints it between 1e-4 and 10^significant, but without
// %g's exponent outside that range: a reader compares 2100 with 999 at a glance, not
// 2.1e+03 with 999. Integer digits are never rounded away (21000, 1477 at 3 digits), and
// small values keep their digits (0.00001234). Non-finite values print as %g does.
inline std::string report_number(double v, int significant = 4) {
  char buf[400];  // "%.*f" of the largest double has 309 integer digits
  if (!std::isfinite(v)) {
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  if (v == 0.0) return "0";  // also -0
  // The decimal exponent after rounding to `significant` digits (9999.6 -> 1.000e+04).
  std::snprintf(buf, sizeof buf, "%.*e", significant - 1, v);
  const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, significant - 1 - exponent), v);
  std::string out = buf;
  if (out.find('.') != std::string::npos) {
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') out.pop_back();
  }
  return out;
}

}  // namespace satsim::runner
