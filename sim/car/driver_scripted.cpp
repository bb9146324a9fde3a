#include "sim/car/driver_scripted.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/input_error.h"

namespace satsim::car {

namespace {

// Index of the segment [i, i+1] holding t, for a trace with at least two points.
template <typename Points>
std::size_t segment_of(const Points& points, double t) {
  auto it = std::upper_bound(points.begin(), points.end(), t,
                             [](double x, const auto& p) { return x < p.time_s; });
  const auto i = static_cast<std::size_t>(it - points.begin());
  return std::clamp<std::size_t>(i, 1, points.size() - 1) - 1;
}

}  // namespace

std::vector<PedalTracePoint> parse_pedal_trace_csv(std::string_view text, const std::string& file) {
  static constexpr const char* kNames[] = {"time_s", "pedal_position", "brake"};
  std::vector<PedalTracePoint> trace;
  CsvReader reader(text, file, {.trim_blanks = true, .skip_comments = true});
  CsvRecord row;
  bool header_allowed = true;
  while (reader.next(row)) {
    if (header_allowed &&
        (row.equals({"time_s", "pedal_position"}) || row.equals({"time_s", "pedal_position", "brake"}))) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    double values[3] = {0.0, 0.0, 0.0};
    for (std::size_t count = 0; count < row.size(); ++count) {
      const CsvField& f = row.fields[count];
      // The first field is located where its text starts, the others just after their comma.
      const InputLocation at{file, f.line, count == 0 ? f.text_column : f.column};
      if (count == 3) throw InputError(at, "row", "more than 3 fields (time_s,pedal_position[,brake])");
      const std::string& field = f.text;
      const char* last = field.data() + field.size();
      auto res = std::from_chars(field.data(), last, values[count]);
      if (field.empty() || res.ec != std::errc() || res.ptr != last) {
        throw InputError(at, kNames[count], "not a number: \"" + field + "\"");
      }
      if (count == 0 && !std::isfinite(values[0])) {
        throw InputError(at, kNames[0], "must be finite, got " + field);
      }
      if (count > 0 && !(values[count] >= 0.0 && values[count] <= 1.0)) {
        throw InputError(at, kNames[count], "must be in [0, 1], got " + field);
      }
      if (count == 0 && !trace.empty() && !(values[0] > trace.back().time_s)) {
        throw InputError(at, kNames[0], "times must increase");
      }
    }
    if (row.size() < 2) {
      throw InputError({file, row.fields.back().line, row.end_column}, kNames[1],
                       "missing field (time_s,pedal_position[,brake])");
    }
    trace.push_back({values[0], values[1], values[2]});
  }
  if (trace.empty()) throw InputError({file, reader.lines_read(), 0}, "trace", "no samples");
  return trace;
}

std::vector<PedalTracePoint> load_pedal_trace_csv(const std::filesystem::path& path) {
  return parse_pedal_trace_csv(read_file(path), path.string());
}

PedalTracePoint pedal_trace_at(const std::vector<PedalTracePoint>& trace, double time_s) {
  if (trace.size() == 1 || time_s <= trace.front().time_s) return trace.front();
  if (time_s >= trace.back().time_s) return trace.back();
  const std::size_t i = segment_of(trace, time_s);
  const PedalTracePoint& a = trace[i];
  const PedalTracePoint& b = trace[i + 1];
  const double w = (time_s - a.time_s) / (b.time_s - a.time_s);
  return {time_s, a.pedal_position + w * (b.pedal_position - a.pedal_position), a.brake + w * (b.brake - a.brake)};
}

SpeedSchedulePoint speed_schedule_at(const std::vector<SpeedSchedulePoint>& schedule, double time_s,
                                     double* slope_mps2) {
  if (slope_mps2 != nullptr) *slope_mps2 = 0.0;
  if (schedule.size() == 1 || time_s <= schedule.front().time_s) return {time_s, schedule.front().speed_mps};
  if (time_s >= schedule.back().time_s) return {time_s, schedule.back().speed_mps};
  const std::size_t i = segment_of(schedule, time_s);
  const SpeedSchedulePoint& a = schedule[i];
  const SpeedSchedulePoint& b = schedule[i + 1];
  const double slope = (b.speed_mps - a.speed_mps) / (b.time_s - a.time_s);
  if (slope_mps2 != nullptr) *slope_mps2 = slope;
  return {time_s, a.speed_mps + slope * (time_s - a.time_s)};
}

void check_scripted_driver_params(const ScriptedDriverParams& p) {
  auto require = [](bool ok, const std::string& field) {
    if (!ok) throw std::invalid_argument("scripted." + field + " is out of range");
  };
  auto in = [](double x, double lo, double hi) { return x >= lo && x <= hi; };  // false for NaN
  auto times_ok = [](const auto& points) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!std::isfinite(points[i].time_s) || (i > 0 && !(points[i].time_s > points[i - 1].time_s))) return false;
    return !points.empty();
  };
  if (p.kind == ScriptedDriverParams::Kind::PedalTrace) {
    require(times_ok(p.pedal_trace), "pedal_trace (non-empty, finite increasing times)");
    for (const auto& pt : p.pedal_trace) {
      require(in(pt.pedal_position, 0.0, 1.0), "pedal_trace.pedal_position");
      require(in(pt.brake, 0.0, 1.0), "pedal_trace.brake");
    }
  } else {
    require(times_ok(p.speed_schedule), "speed_schedule (non-empty, finite increasing times)");
    for (const auto& pt : p.speed_schedule) require(in(pt.speed_mps, 0.0, 60.0), "speed_schedule.speed_mps");
  }
  require(p.speed_time_constant_s > 0.0 && p.speed_time_constant_s <= 60.0, "speed_time_constant_s");
  require(p.max_accel_mps2 > 0.0 && p.max_accel_mps2 <= 10.0, "max_accel_mps2");
  require(in(p.foot_transfer_s, 0.0, 5.0), "foot_transfer_s");
  require(in(p.brake_margin_mps2, 0.0, 10.0), "brake_margin_mps2");
  check_foot_admittance(p.tracking_foot, "scripted.tracking_foot");
}

ScriptedDriver::ScriptedDriver(const ScriptedDriverParams& params, const VehicleParams& vehicle,
                               const PedalParams& pedal, double dt_s)
    : params_(params), vehicle_(vehicle), pedal_(pedal), dt_s_(dt_s),
      placement_(params.foot_transfer_s, params.brake_margin_mps2) {
  check_scripted_driver_params(params_);
}

const DriverOutput& ScriptedDriver::step(const DriverObservation& obs) {
  if (params_.kind == ScriptedDriverParams::Kind::PedalTrace) {
    const PedalTracePoint p = pedal_trace_at(params_.pedal_trace, obs.time_s);
    out_ = DriverOutput{};
    out_.foot = foot_on_gas(pedal_, params_.tracking_foot, p.pedal_position);
    out_.brake = p.brake;
    return out_;
  }
  double slope_mps2 = 0.0;
  const SpeedSchedulePoint ref = speed_schedule_at(params_.speed_schedule, obs.time_s, &slope_mps2);
  const double wanted = std::clamp((ref.speed_mps - obs.ego_speed_mps) / params_.speed_time_constant_s + slope_mps2,
                                   -vehicle_.powertrain.max_brake_decel_mps2, params_.max_accel_mps2);
  placement_.advance(dt_s_);
  placement_.decide(wanted, engine_braking_decel_mps2(vehicle_, std::max(0.0, obs.ego_speed_mps)));
  out_ = pedal_commands(vehicle_, pedal_, params_.tracking_foot, placement_.where(), wanted, obs.ego_speed_mps);
  return out_;
}

}  // namespace satsim::car
