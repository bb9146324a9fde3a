#pragma once
// Text helpers shared by the sweep tables (results.csv, report.md) of both modes, so
// that a gridworld and a car-following report quote and round numbers the same way.

#include <cstdio>
#include <string>

namespace satsim::runner {

// A CSV field: as it is, or in double quotes (inner quotes doubled) when it holds a
// comma, a quote or a newline (RFC 4180).
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A number in a report table: 4 significant digits.
inline std::string report_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace satsim::runner
