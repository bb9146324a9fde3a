#pragma once
// The error of a run whose numbers went bad: a NaN or an infinity in the physics or in
// a learned table. Its message is one line, "where: what", e.g.
//   training, t = 312.467 s: ego speed (ego_speed_mps) is nan
//   greedy, world 0, learner 3, epoch 17: table Q at state 12, action 3 is inf
// `where` grows outward as the error passes up (segment or epoch, then learner and
// world); `satsim run` prints it after the scenario file and exits with code 1.

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/number_text.h"

namespace satsim {

class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string where, std::string problem)
      : std::runtime_error(where.empty() ? problem : where + ": " + problem),
        where_(std::move(where)),
        problem_(std::move(problem)) {}

  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

  // The same error placed inside `outer`: "outer, where: problem" ("outer: problem" when
  // where is empty).
  NumericalError within(std::string_view outer) const {
    std::string w(outer);
    if (!where_.empty()) w += ", " + where_;
    return NumericalError(std::move(w), problem_);
  }

 private:
  std::string where_;
  std::string problem_;
};

// "nan" (whatever its sign bit), "inf", "-inf"; a finite value with 17 significant digits.
inline std::string value_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return significant_number(v, 17);
}

// "t = 312.467 s": simulated time to the millisecond.
inline std::string time_text(double time_s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.3f s", time_s);
  return buf;
}

}  // namespace satsim
