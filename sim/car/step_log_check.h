#pragma once
// What a step log may hold, checked as strictly as a scenario: `satsim render` draws logs
// a user hands it, and a value no simulation can log (a NaN cell, time going backwards or
// to 1e300, a bin of 999999, an action of -2^31) would otherwise be drawn, or make the
// renderer plan billions of frames.

#include <span>
#include <string>

#include "sim/car/step_record.h"

namespace satsim::car {

// The latest time a log may reach: 10^6 s, eleven and a half simulated days (our choice;
// car-following runs are bounded by the same number of steps long before).
inline constexpr double kMaxLogTime_s = 1e6;

// The largest magnitude of any other real value: 10^9 (positions, speeds, forces; our choice).
inline constexpr double kMaxLogMagnitude = 1e9;

// Throws InputError "file:line: column: message" (line: the row's line in the file, the
// header being line 1) at the first value that is not finite, out of its range (bins
// 0..8, state_bin = headway_bin x 9 + inverse_ttc_bin, action 0..2, pedals 0..1, flags
// 0 or 1, headway >= 0, times in [0, kMaxLogTime_s]), or at a time not later than the
// row before it.
void check_step_log(std::span<const StepRecord> records, const std::string& file);

}  // namespace satsim::car
