#pragma once
// A scripted driver for replay and regression: either plays back a pedal trace
// (time_s, pedal_position[, brake], linearly interpolated, held before the first and
// after the last sample) with a stiff tracking foot, or follows a speed schedule through
// the same powertrain inversion and gas/brake logic as the synthetic driver, without
// delay or noise.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/car/driver.h"

namespace satsim::car {

struct PedalTracePoint {
  double time_s = 0.0;
  double pedal_position = 0.0;  // 0..1
  double brake = 0.0;           // 0..1
};

struct SpeedSchedulePoint {
  double time_s = 0.0;
  double speed_mps = 0.0;
};

struct ScriptedDriverParams {
  enum class Kind { PedalTrace, SpeedSchedule };
  Kind kind = Kind::PedalTrace;
  std::vector<PedalTracePoint> pedal_trace;       // strictly increasing times
  std::vector<SpeedSchedulePoint> speed_schedule; // strictly increasing times
  // A stiff foot (20 kN/m on the pad, damping ratio ~0.9) follows the trace within
  // 25 N / 20.3 kN/m = 1.2 mm (0.02 of travel) even against the large haptic force.
  FootAdmittance tracking_foot = {20000.0, 250.0};
  double speed_time_constant_s = 2.0;   // speed-error feedback: a = (v_ref - v) / tau + dv_ref/dt
  double max_accel_mps2 = 2.0;          // clip of the speed-follower's wanted acceleration
  double foot_transfer_s = 0.45;
  double brake_margin_mps2 = 0.15;
};

// Parses "time_s,pedal_position[,brake]" lines (an optional header line of exactly those
// names first; '#' lines and blank lines skipped). Throws satsim::InputError with
// file:line:column on a malformed number, a value outside [0, 1], a time that does not
// increase, a wrong field count, or no samples.
std::vector<PedalTracePoint> parse_pedal_trace_csv(std::string_view text, const std::string& file);
std::vector<PedalTracePoint> load_pedal_trace_csv(const std::filesystem::path& path);

// Linear interpolation of a trace at time_s (held outside its span).
PedalTracePoint pedal_trace_at(const std::vector<PedalTracePoint>& trace, double time_s);
// Linear interpolation of a schedule: {speed, slope} at time_s (held, slope 0, outside).
SpeedSchedulePoint speed_schedule_at(const std::vector<SpeedSchedulePoint>& schedule, double time_s,
                                     double* slope_mps2 = nullptr);

// Throws std::invalid_argument naming the field ("scripted.speed_time_constant_s is out of
// range") unless: the script in use is non-empty with finite, strictly increasing times,
// pedal and brake in [0, 1] and speeds in [0, 60] m/s; speed_time_constant_s in (0, 60] s
// (it divides the speed error); max_accel_mps2 in (0, 10]; foot_transfer_s in [0, 5] s;
// brake_margin_mps2 in [0, 10]; the tracking foot as check_foot_admittance.
void check_scripted_driver_params(const ScriptedDriverParams& p);

class ScriptedDriver {
 public:
  // Throws std::invalid_argument as check_scripted_driver_params.
  ScriptedDriver(const ScriptedDriverParams& params, const VehicleParams& vehicle, const PedalParams& pedal,
                 double dt_s);
  const DriverOutput& step(const DriverObservation& obs);
  const DriverOutput& output() const { return out_; }

 private:
  ScriptedDriverParams params_;
  VehicleParams vehicle_;
  PedalParams pedal_;
  double dt_s_;
  FootPlacement placement_;
  DriverOutput out_;
};

}  // namespace satsim::car
