#include "sim/car/sensors.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace satsim::car {

double time_headway_s(const SensorParams& p, double gap_m, double ego_speed_mps) {
  if (gap_m <= 0.0) return 0.0;
  if (ego_speed_mps < p.min_speed_mps) return p.headway_cap_s;
  return std::min(p.headway_cap_s, gap_m / ego_speed_mps);
}

double inverse_ttc_per_s(const SensorParams& p, double gap_m, double ego_speed_mps,
                         double lead_speed_mps) {
  const double ittc = (ego_speed_mps - lead_speed_mps) / std::max(p.min_gap_m, gap_m);
  return std::clamp(ittc, -p.inverse_ttc_cap_per_s, p.inverse_ttc_cap_per_s);
}

std::int32_t bin_of(const std::array<double, 8>& edges, double x) {
  return static_cast<std::int32_t>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin());
}

SensorReading sense(const SensorParams& p, double gap_m, double ego_speed_mps, double lead_speed_mps) {
  SensorReading r;
  r.headway_s = time_headway_s(p, gap_m, ego_speed_mps);
  r.inverse_ttc_per_s = inverse_ttc_per_s(p, gap_m, ego_speed_mps, lead_speed_mps);
  r.headway_bin = bin_of(p.headway_edges_s, r.headway_s);
  r.inverse_ttc_bin = bin_of(p.inverse_ttc_edges_per_s, r.inverse_ttc_per_s);
  r.state_bin = r.headway_bin * kBinsPerAxis + r.inverse_ttc_bin;
  return r;
}

void check_sensor_params(const SensorParams& p) {
  auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("sensors.") + field + " is out of range");
  };
  require(p.headway_cap_s > 0.0, "headway_cap_s");
  require(p.min_speed_mps > 0.0, "min_speed_mps");
  require(p.min_gap_m > 0.0, "min_gap_m");
  require(p.inverse_ttc_cap_per_s > 0.0, "inverse_ttc_cap_per_s");
  auto increasing = [](const std::array<double, 8>& e) {
    return std::adjacent_find(e.begin(), e.end(), [](double a, double b) { return !(a < b); }) == e.end();
  };
  require(increasing(p.headway_edges_s), "headway_edges_s");
  require(increasing(p.inverse_ttc_edges_per_s), "inverse_ttc_edges_per_s");
}

}  // namespace satsim::car
