#include "sim/car/lead_profile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/input_error.h"
#include "core/number_text.h"

namespace satsim::car {
namespace {

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument(field + ": must be " + rule);
}

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }
bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

// Appends a knot, merging it into the last one when the times coincide (a zero-length
// segment carries no information and would break the strict ordering).
void push_knot(std::vector<SpeedKnot>& knots, double time_s, double speed_mps) {
  if (!knots.empty() && time_s <= knots.back().time_s) {
    knots.back().speed_mps = speed_mps;
    return;
  }
  knots.push_back({time_s, speed_mps});
}

// Linear speed change at a constant rate: the time it takes from `from` to `to`.
double ramp_s(double from_mps, double to_mps, double rate_mps2) { return std::abs(to_mps - from_mps) / rate_mps2; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

void validate(const SinusoidParams& p, const std::string& prefix) {
  require(finite_nonneg(p.mean_speed_mps) && p.mean_speed_mps <= 60.0, prefix + "mean_speed_mps", "in [0, 60]");
  require(finite_nonneg(p.amplitude_mps) && p.amplitude_mps <= p.mean_speed_mps, prefix + "amplitude_mps",
          "in [0, mean_speed_mps]");
  require(finite_positive(p.period_s), prefix + "period_s", "> 0");
  require(std::isfinite(p.phase_rad), prefix + "phase_rad", "finite");
}

void validate(const RandomBrakingParams& p, const std::string& prefix) {
  require(finite_nonneg(p.cruise_speed_mps) && p.cruise_speed_mps <= 60.0, prefix + "cruise_speed_mps",
          "in [0, 60]");
  require(finite_positive(p.interval_min_s), prefix + "interval_min_s", "> 0");
  require(std::isfinite(p.interval_max_s) && p.interval_max_s >= p.interval_min_s, prefix + "interval_max_s",
          ">= interval_min_s");
  require(finite_positive(p.decel_min_mps2) && p.decel_min_mps2 <= 10.0, prefix + "decel_min_mps2", "in (0, 10]");
  require(std::isfinite(p.decel_max_mps2) && p.decel_max_mps2 >= p.decel_min_mps2 && p.decel_max_mps2 <= 10.0,
          prefix + "decel_max_mps2", "in [decel_min_mps2, 10]");
  require(finite_positive(p.duration_min_s), prefix + "duration_min_s", "> 0");
  require(std::isfinite(p.duration_max_s) && p.duration_max_s >= p.duration_min_s, prefix + "duration_max_s",
          ">= duration_min_s");
  require(finite_positive(p.recovery_accel_mps2) && p.recovery_accel_mps2 <= 10.0, prefix + "recovery_accel_mps2",
          "in (0, 10]");
  require(finite_positive(p.horizon_s) && p.horizon_s <= 1.0e6, prefix + "horizon_s", "in (0, 1e6]");
}

void validate(const StopAndGoParams& p, const std::string& prefix) {
  require(finite_nonneg(p.high_speed_mps) && p.high_speed_mps <= 60.0, prefix + "high_speed_mps", "in [0, 60]");
  require(finite_nonneg(p.low_speed_mps) && p.low_speed_mps <= p.high_speed_mps, prefix + "low_speed_mps",
          "in [0, high_speed_mps]");
  require(finite_positive(p.cruise_s), prefix + "cruise_s", "> 0");
  require(finite_nonneg(p.stop_s), prefix + "stop_s", ">= 0");
  require(finite_positive(p.decel_mps2) && p.decel_mps2 <= 10.0, prefix + "decel_mps2", "in (0, 10]");
  require(finite_positive(p.accel_mps2) && p.accel_mps2 <= 10.0, prefix + "accel_mps2", "in (0, 10]");
  require(finite_positive(p.horizon_s) && p.horizon_s <= 1.0e6, prefix + "horizon_s", "in (0, 1e6]");
}

LeadProfile::LeadProfile(Kind kind, std::vector<SpeedKnot> knots, SinusoidParams sine)
    : kind_(kind), knots_(std::move(knots)), sine_(sine) {}

LeadProfile LeadProfile::constant(double speed_mps) {
  require(finite_nonneg(speed_mps), "lead.constant.speed_mps", "finite and >= 0");
  return LeadProfile(Kind::Constant, {{0.0, speed_mps}});
}

LeadProfile LeadProfile::schedule(std::vector<SpeedKnot> knots) {
  require(!knots.empty(), "lead.schedule", "non-empty");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const std::string at = "lead.schedule[" + std::to_string(i) + "]";
    require(std::isfinite(knots[i].time_s), at + ".time_s", "finite");
    require(finite_nonneg(knots[i].speed_mps), at + ".speed_mps", "finite and >= 0");
    if (i > 0) require(knots[i].time_s > knots[i - 1].time_s, at + ".time_s", "after the previous knot's");
  }
  return LeadProfile(Kind::Schedule, std::move(knots));
}

LeadProfile LeadProfile::sinusoid(const SinusoidParams& p) {
  validate(p);
  return LeadProfile(Kind::Sinusoid, {}, p);
}

LeadProfile LeadProfile::random_braking(const RandomBrakingParams& p, Rng& rng) {
  validate(p);
  std::vector<SpeedKnot> knots;
  const double v0 = p.cruise_speed_mps;
  double t = 0.0;
  push_knot(knots, t, v0);
  // Draw order per event is fixed (interval, decel, duration): outputs depend on it.
  for (;;) {
    t += rng.uniform(p.interval_min_s, p.interval_max_s);
    if (t >= p.horizon_s) break;
    const double decel = rng.uniform(p.decel_min_mps2, p.decel_max_mps2);
    const double duration = rng.uniform(p.duration_min_s, p.duration_max_s);
    const double v_low = std::max(0.0, v0 - decel * duration);
    push_knot(knots, t, v0);
    t += ramp_s(v0, v_low, decel);
    push_knot(knots, t, v_low);
    t += duration - ramp_s(v0, v_low, decel);  // at standstill for the rest of the event
    push_knot(knots, t, v_low);
    t += ramp_s(v_low, v0, p.recovery_accel_mps2);
    push_knot(knots, t, v0);
  }
  return LeadProfile(Kind::RandomBraking, std::move(knots));
}

LeadProfile LeadProfile::stop_and_go(const StopAndGoParams& p) {
  validate(p);
  std::vector<SpeedKnot> knots;
  const double hi = p.high_speed_mps;
  const double lo = p.low_speed_mps;
  double t = 0.0;
  push_knot(knots, t, hi);
  while (t < p.horizon_s) {
    t += p.cruise_s;
    push_knot(knots, t, hi);
    t += ramp_s(hi, lo, p.decel_mps2);
    push_knot(knots, t, lo);
    t += p.stop_s;
    push_knot(knots, t, lo);
    t += ramp_s(lo, hi, p.accel_mps2);
    push_knot(knots, t, hi);
  }
  return LeadProfile(Kind::StopAndGo, std::move(knots));
}

LeadProfile LeadProfile::recorded_trace(const std::filesystem::path& csv_path) {
  return parse_trace(read_file(csv_path), csv_path.string());
}

LeadProfile LeadProfile::parse_trace(std::string_view csv_text, const std::string& file_name) {
  std::vector<SpeedKnot> knots;
  CsvReader reader(csv_text, file_name, {.trim_blanks = true, .skip_comments = true});
  CsvRecord row;
  while (reader.next(row)) {
    if (row.size() != 2) {
      throw InputError({file_name, row.line, 0}, "",
                       "expected 2 comma-separated fields (time_s,speed_mps), got \"" + std::string(trim(row.text)) +
                           "\"");
    }
    if (knots.empty() && row.line == 1 && row.equals({"time_s", "speed_mps"})) continue;  // header
    const char* names[2] = {"time_s", "speed_mps"};
    double values[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      const CsvField& f = row.fields[k];
      const char* last = f.text.data() + f.text.size();
      const auto [ptr, ec] = std::from_chars(f.text.data(), last, values[k]);
      if (f.text.empty() || ec != std::errc() || ptr != last || !std::isfinite(values[k])) {
        throw InputError({file_name, f.line, f.text_column}, names[k], "not a finite number: \"" + f.text + "\"");
      }
    }
    const CsvField& f_time = row.fields[0];
    const CsvField& f_speed = row.fields[1];
    if (values[1] < 0.0) {
      throw InputError({file_name, f_speed.line, f_speed.text_column}, "speed_mps",
                       "must be >= 0, got " + f_speed.text);
    }
    if (!knots.empty() && values[0] <= knots.back().time_s) {
      throw InputError({file_name, f_time.line, f_time.text_column}, "time_s",
                       "must increase, got " + f_time.text + " after " + shortest_number(knots.back().time_s));
    }
    knots.push_back({values[0], values[1]});
  }
  if (knots.empty()) throw InputError({file_name, 0, 0}, "", "no data rows (expected time_s,speed_mps)");
  return LeadProfile(Kind::RecordedTrace, std::move(knots));
}

std::size_t LeadProfile::segment(double time_s) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), time_s,
                                   [](double t, const SpeedKnot& k) { return t < k.time_s; });
  return static_cast<std::size_t>(it - knots_.begin());  // number of knots at or before time_s
}

double LeadProfile::target_speed_mps(double time_s) const {
  if (kind_ == Kind::Sinusoid) {
    const double w = 2.0 * std::numbers::pi / sine_.period_s;
    return sine_.mean_speed_mps + sine_.amplitude_mps * std::sin(w * time_s + sine_.phase_rad);
  }
  const std::size_t n = segment(time_s);
  if (n == 0) return knots_.front().speed_mps;
  if (n == knots_.size()) return knots_.back().speed_mps;
  const SpeedKnot& a = knots_[n - 1];
  const SpeedKnot& b = knots_[n];
  return a.speed_mps + (b.speed_mps - a.speed_mps) * (time_s - a.time_s) / (b.time_s - a.time_s);
}

double LeadProfile::target_accel_mps2(double time_s) const {
  if (kind_ == Kind::Sinusoid) {
    const double w = 2.0 * std::numbers::pi / sine_.period_s;
    return sine_.amplitude_mps * w * std::cos(w * time_s + sine_.phase_rad);
  }
  const std::size_t n = segment(time_s);
  if (n == 0 || n == knots_.size()) return 0.0;
  const SpeedKnot& a = knots_[n - 1];
  const SpeedKnot& b = knots_[n];
  return (b.speed_mps - a.speed_mps) / (b.time_s - a.time_s);
}

LeadProfile make_lead_profile(const LeadProfileSpec& spec, std::uint64_t seed) {
  switch (spec.kind) {
    case LeadProfileSpec::Kind::Constant: return LeadProfile::constant(spec.constant_speed_mps);
    case LeadProfileSpec::Kind::Sinusoid: return LeadProfile::sinusoid(spec.sinusoid);
    case LeadProfileSpec::Kind::StopAndGo: return LeadProfile::stop_and_go(spec.stop_and_go);
    case LeadProfileSpec::Kind::Schedule: return LeadProfile::schedule(spec.schedule);
    case LeadProfileSpec::Kind::RandomBraking: break;
  }
  Rng rng(seed);
  return LeadProfile::random_braking(spec.random_braking, rng);
}

}  // namespace satsim::car
