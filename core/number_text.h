#pragma once
// Numbers as text, C locale, so the bytes depend only on the value: the shortest text that
// reads back as the same double (CSV tables, sweep plans), or a fixed count of significant
// digits (messages, table files). Report tables round instead (report_number,
// runner/stats/report_text.h); the step log's rows format in place for speed (sim/car/step_log.h).

#include <charconv>
#include <cstdio>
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

}  // namespace satsim
