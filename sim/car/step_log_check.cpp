#include "sim/car/step_log_check.h"

#include <cmath>

#include "core/input_error.h"
#include "core/number_text.h"

namespace satsim::car {

void check_step_log(std::span<const StepRecord> records, const std::string& file) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const StepRecord& r = records[i];
    const InputLocation at{file, static_cast<int>(i) + 2, 0};
    auto fail = [&](std::string_view column, const std::string& message) {
      throw InputError(at, std::string(column), message);
    };
    const double reals[] = {r.time_s,          r.lead_position_m, r.ego_position_m, r.lead_speed_mps,
                            r.ego_speed_mps,   r.lead_accel_mps2, r.ego_accel_mps2, r.gap_m,
                            r.headway_s,       r.inverse_ttc_per_s, r.pedal_position, r.brake_pedal,
                            r.foot_force_N,    r.haptic_force_N,  r.reward};
    const char* real_names[] = {"time_s",          "lead_position_m", "ego_position_m", "lead_speed_mps",
                                "ego_speed_mps",   "lead_accel_mps2", "ego_accel_mps2", "gap_m",
                                "headway_s",       "inverse_ttc_per_s", "pedal_position", "brake_pedal",
                                "foot_force_N",    "haptic_force_N",  "reward"};
    for (std::size_t k = 0; k < std::size(reals); ++k)
      if (!std::isfinite(reals[k]))
        fail(real_names[k], "must be a finite number, got " + significant_number(reals[k], 9));
    if (r.time_s < 0 || r.time_s > kMaxLogTime_s)
      fail("time_s", "must be in [0, 1e6] s, got " + significant_number(r.time_s, 9));
    for (std::size_t k = 0; k < std::size(reals); ++k)
      if (std::fabs(reals[k]) > kMaxLogMagnitude)
        fail(real_names[k], "must be within +-1e9, got " + significant_number(reals[k], 9));
    if (i > 0 && !(r.time_s > records[i - 1].time_s))
      fail("time_s", "must be later than the row before (" + significant_number(records[i - 1].time_s, 9) +
                         "), got " + significant_number(r.time_s, 9));
    if (r.headway_s < 0) fail("headway_s", "must be >= 0, got " + significant_number(r.headway_s, 9));
    if (r.pedal_position < 0 || r.pedal_position > 1)
      fail("pedal_position", "must be in [0, 1], got " + significant_number(r.pedal_position, 9));
    if (r.brake_pedal < 0 || r.brake_pedal > 1)
      fail("brake_pedal", "must be in [0, 1], got " + significant_number(r.brake_pedal, 9));
    auto integer_in = [&](std::string_view column, std::int32_t v, std::int32_t lo, std::int32_t hi) {
      if (v < lo || v > hi)
        fail(column, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    };
    integer_in("headway_bin", r.headway_bin, 0, 8);
    integer_in("inverse_ttc_bin", r.inverse_ttc_bin, 0, 8);
    integer_in("state_bin", r.state_bin, 0, 80);
    if (r.state_bin != r.headway_bin * 9 + r.inverse_ttc_bin)
      fail("state_bin", "must be headway_bin x 9 + inverse_ttc_bin (" +
                            std::to_string(r.headway_bin * 9 + r.inverse_ttc_bin) + "), got " +
                            std::to_string(r.state_bin));
    integer_in("action", r.action, 0, 2);
    integer_in("eyes_on_road", r.eyes_on_road, 0, 1);
    integer_in("collision", r.collision, 0, 1);
  }
}

}  // namespace satsim::car
