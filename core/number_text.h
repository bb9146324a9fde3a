#pragma once
// Numbers as text, C locale, so the bytes depend only on the value: the shortest text that
// reads back as the same double (CSV tables, sweep plans), or a fixed count of significant
// digits (messages, table files), or rounded for a reader (report tables, report_number).
// The step log's rows format in place for speed (sim/car/step_log.h).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace satsim {

// "0.1", "1", "1e+300", "-0", "inf", "nan": std::to_chars without a precision.
inline std::string shortest_number(double v) {
  char buf[32];  // the longest shortest double, "-2.2250738585072014e-308", is 24 bytes
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// printf's "%.*g": `digits` significant digits, trailing zeros dropped, an exponent below
// 1e-4 and from 10^digits; "nan", "-nan", "inf" as printf prints them.
inline std::string significant_number(double v, int digits) {
  char buf[40];  // "%.17g" of a double needs at most 24 bytes
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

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

}  // namespace satsim
