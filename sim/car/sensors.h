#pragma once
// What the learner senses: time headway and inverse time to contact, and their 9 x 9
// discretisation (the paper's state space, Section 5.1).
//
//   headway_s         = gap / v_ego                 (how long until ego reaches the lead's
//                                                    current position)
//   inverse_ttc_per_s = (v_ego - v_lead) / gap      (> 0 closing, 0 at constant gap)
//
// Guards: below min_speed_mps the headway is headway_cap_s (a stopped car is never
// "close in time"); the headway is also capped at headway_cap_s and is 0 for a gap <= 0.
// The gap in the inverse TTC is floored at min_gap_m and the result clipped to
// +-inverse_ttc_cap_per_s, so contact gives the cap instead of a division by zero.

#include <array>
#include <cstdint>

namespace satsim::car {

inline constexpr int kBinsPerAxis = 9;
inline constexpr int kStateCount = kBinsPerAxis * kBinsPerAxis;

struct SensorParams {
  double headway_cap_s = 10.0;          // also the value for a stopped ego
  double min_speed_mps = 0.1;           // below this the headway is the cap
  double min_gap_m = 0.1;               // floor of the gap in the inverse TTC
  double inverse_ttc_cap_per_s = 10.0;  // |inverse TTC| clip
  // 8 increasing edges make 9 bins: bin k holds edges[k-1] <= x < edges[k]. Bin 4 (the
  // middle) is the paper's ideal following: headway 1.5-2 s, inverse TTC about 0.
  std::array<double, 8> headway_edges_s = {0.5, 0.8, 1.1, 1.5, 2.0, 2.5, 3.2, 4.5};
  std::array<double, 8> inverse_ttc_edges_per_s = {-0.3, -0.15, -0.07, -0.02, 0.02, 0.07, 0.15, 0.3};
};

struct SensorReading {
  double headway_s = 0.0;
  double inverse_ttc_per_s = 0.0;
  std::int32_t headway_bin = 0;      // 0..8
  std::int32_t inverse_ttc_bin = 0;  // 0..8
  std::int32_t state_bin = 0;        // headway_bin * 9 + inverse_ttc_bin, 0..80
};

double time_headway_s(const SensorParams& p, double gap_m, double ego_speed_mps);
double inverse_ttc_per_s(const SensorParams& p, double gap_m, double ego_speed_mps,
                         double lead_speed_mps);

// Number of edges <= x: the bin index 0..8.
std::int32_t bin_of(const std::array<double, 8>& edges, double x);

SensorReading sense(const SensorParams& p, double gap_m, double ego_speed_mps, double lead_speed_mps);

// Throws std::invalid_argument when edges are not strictly increasing or a cap is <= 0.
void check_sensor_params(const SensorParams& p);

}  // namespace satsim::car
