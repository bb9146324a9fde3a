#pragma once
// Target speed of the lead car as a function of time. Immutable once built: the seeded
// kind draws all its events from the Rng at construction, so evaluating the profile has
// no side effects and any time can be queried in any order.
//
// Every kind except the sinusoid is stored as a piecewise-linear speed schedule: speed
// is linear between knots, held at the first knot's speed before it and at the last
// knot's speed after it; target_accel_mps2 is the slope of the segment (0 outside).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"

namespace satsim::car {

struct SpeedKnot {
  double time_s = 0.0;
  double speed_mps = 0.0;
};

struct SinusoidParams {
  double mean_speed_mps = 25.0;
  double amplitude_mps = 3.0;    // mean - amplitude must be >= 0
  double period_s = 30.0;
  double phase_rad = 0.0;        // v(t) = mean + amplitude * sin(2 pi t / period + phase)
};

// Cruise at cruise_speed_mps; at random times brake at a random deceleration for a random
// duration (not below 0 m/s), then accelerate back to cruise at recovery_accel_mps2. The
// next event starts a random interval after the previous recovery ends.
struct RandomBrakingParams {
  double cruise_speed_mps = 25.0;
  double interval_min_s = 15.0;       // quiet time between events, uniform in [min, max]
  double interval_max_s = 45.0;
  double decel_min_mps2 = 1.0;        // braking deceleration, uniform in [min, max]
  double decel_max_mps2 = 6.0;
  double duration_min_s = 1.0;        // braking duration, uniform in [min, max]
  double duration_max_s = 4.0;
  double recovery_accel_mps2 = 1.0;
  double horizon_s = 3600.0;          // events are drawn up to here; cruise after
};

// Repeating cycle: cruise at high_speed_mps for cruise_s, brake at decel_mps2 to
// low_speed_mps, hold for stop_s, accelerate at accel_mps2 back to high_speed_mps.
struct StopAndGoParams {
  double high_speed_mps = 15.0;
  double low_speed_mps = 0.0;
  double cruise_s = 20.0;
  double stop_s = 5.0;
  double decel_mps2 = 2.0;
  double accel_mps2 = 1.5;
  double horizon_s = 3600.0;          // cycles are laid out up to here; last speed after
};

// Each throws std::invalid_argument naming the field (prefix + field) when out of range.
void validate(const SinusoidParams& p, const std::string& prefix = "lead.sinusoid.");
void validate(const RandomBrakingParams& p, const std::string& prefix = "lead.random_braking.");
void validate(const StopAndGoParams& p, const std::string& prefix = "lead.stop_and_go.");

class LeadProfile {
 public:
  enum class Kind { Constant, Schedule, Sinusoid, RandomBraking, StopAndGo, RecordedTrace };

  static LeadProfile constant(double speed_mps);  // throws std::invalid_argument if < 0
  // Knots with strictly increasing times and speeds >= 0 (at least one); else invalid_argument.
  static LeadProfile schedule(std::vector<SpeedKnot> knots);
  static LeadProfile sinusoid(const SinusoidParams& p);
  static LeadProfile random_braking(const RandomBrakingParams& p, Rng& rng);
  static LeadProfile stop_and_go(const StopAndGoParams& p);
  // CSV of "time_s,speed_mps" rows, optional header row with exactly those names, blank lines
  // and lines starting with '#' skipped. Times strictly increasing, speeds finite and >= 0,
  // at least one row. A bad file throws InputError("file:line:col: column: message").
  static LeadProfile recorded_trace(const std::filesystem::path& csv_path);
  static LeadProfile parse_trace(std::string_view csv_text, const std::string& file_name);

  double target_speed_mps(double time_s) const;
  double target_accel_mps2(double time_s) const;

  Kind kind() const { return kind_; }
  const std::vector<SpeedKnot>& knots() const { return knots_; }  // empty for Sinusoid

 private:
  LeadProfile(Kind kind, std::vector<SpeedKnot> knots, SinusoidParams sine = {});
  std::size_t segment(double time_s) const;  // number of knots with time_s <= t

  Kind kind_;
  std::vector<SpeedKnot> knots_;
  SinusoidParams sine_;
};

// Which profile a segment's lead follows, before its seed: the random-braking kind is
// drawn from a seed per segment, the other kinds are the same in every segment.
struct LeadProfileSpec {
  enum class Kind { Constant, RandomBraking, Sinusoid, StopAndGo, Schedule };
  Kind kind = Kind::RandomBraking;
  double constant_speed_mps = 25.0;
  RandomBrakingParams random_braking;
  SinusoidParams sinusoid;
  StopAndGoParams stop_and_go;
  std::vector<SpeedKnot> schedule;  // Kind::Schedule (inline, or read from a trace file)
};

// The profile of `spec`; a random-braking one draws its events from Rng(seed).
LeadProfile make_lead_profile(const LeadProfileSpec& spec, std::uint64_t seed);

}  // namespace satsim::car
