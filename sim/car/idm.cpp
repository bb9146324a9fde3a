#include "sim/car/idm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace satsim::car {

namespace {
constexpr double kMinGap_m = 0.01;
}

double idm_desired_gap_m(const IdmParams& p, double speed_mps, double closing_speed_mps) {
  const double dynamic = speed_mps * p.time_headway_s +
                         speed_mps * closing_speed_mps /
                             (2.0 * std::sqrt(p.max_accel_mps2 * p.comfort_decel_mps2));
  return p.min_gap_m + std::max(0.0, dynamic);
}

double idm_free_accel_mps2(const IdmParams& p, double speed_mps) {
  const double ratio = std::max(0.0, speed_mps) / p.desired_speed_mps;
  return p.max_accel_mps2 * (1.0 - std::pow(ratio, p.delta));
}

double idm_accel_mps2(const IdmParams& p, double speed_mps, double gap_m, double lead_speed_mps) {
  const double s_star = idm_desired_gap_m(p, speed_mps, speed_mps - lead_speed_mps);
  const double s = std::max(kMinGap_m, gap_m);
  return idm_free_accel_mps2(p, speed_mps) - p.max_accel_mps2 * (s_star / s) * (s_star / s);
}

double idm_equilibrium_gap_m(const IdmParams& p, double speed_mps) {
  const double free = 1.0 - std::pow(std::max(0.0, speed_mps) / p.desired_speed_mps, p.delta);
  if (free <= 0.0) return std::numeric_limits<double>::infinity();
  return idm_desired_gap_m(p, speed_mps, 0.0) / std::sqrt(free);
}

void check_idm_params(const IdmParams& p) {
  auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("idm.") + field + " is out of range");
  };
  require(p.max_accel_mps2 > 0.0, "max_accel_mps2");
  require(p.comfort_decel_mps2 > 0.0, "comfort_decel_mps2");
  require(p.min_gap_m >= 0.0, "min_gap_m");
  require(p.time_headway_s >= 0.0, "time_headway_s");
  require(p.delta > 0.0, "delta");
  require(p.desired_speed_mps > 0.0, "desired_speed_mps");
}

}  // namespace satsim::car
