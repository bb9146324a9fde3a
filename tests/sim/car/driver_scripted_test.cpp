// sim/car/driver_scripted.h: pedal traces parsed and played back, speed schedules followed,
// bad traces and settings reported by file, line and name.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/input_error.h"
#include "sim/car/driver.h"
#include "sim/car/driver_scripted.h"

namespace satsim::car {
namespace {

constexpr double kDt = 1.0 / 120.0;

std::string scripted_check_error(const ScriptedDriverParams& p) {
  try {
    check_scripted_driver_params(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

ScriptedDriverParams a_schedule() {
  ScriptedDriverParams p;
  p.kind = ScriptedDriverParams::Kind::SpeedSchedule;
  p.speed_schedule = {{0.0, 20.0}, {10.0, 25.0}};
  return p;
}

TEST(ScriptedDriver, ParsesAPedalTrace) {
  const auto trace = parse_pedal_trace_csv("# recorded\ntime_s,pedal_position,brake\n0,0.2\n1.0, 0.4 ,0\n\n2,0,0.5\n",
                                           "t.csv");
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_EQ(trace[1].pedal_position, 0.4);
  EXPECT_EQ(trace[2].brake, 0.5);
  const PedalTracePoint mid = pedal_trace_at(trace, 1.5);
  EXPECT_DOUBLE_EQ(mid.pedal_position, 0.2);
  EXPECT_DOUBLE_EQ(mid.brake, 0.25);
  EXPECT_DOUBLE_EQ(pedal_trace_at(trace, -1.0).pedal_position, 0.2);
  EXPECT_DOUBLE_EQ(pedal_trace_at(trace, 9.0).brake, 0.5);
}

std::string trace_error(const std::string& text) {
  try {
    parse_pedal_trace_csv(text, "trace.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScriptedDriver, BadTraceReportsFileAndLine) {
  EXPECT_EQ(trace_error("0,0.1\n1,1.5\n"), "trace.csv:2:3: pedal_position: must be in [0, 1], got 1.5");
  EXPECT_EQ(trace_error("0,0.1\n0,0.2\n").rfind("trace.csv:2:1: time_s: times must increase", 0), 0u);
  EXPECT_EQ(trace_error("0,0.1\n1,abc\n").rfind("trace.csv:2:3: pedal_position: not a number", 0), 0u);
  EXPECT_EQ(trace_error("time_s,pedal_position\n0\n").rfind("trace.csv:2:", 0), 0u);
  EXPECT_EQ(trace_error("0,0.1,0,4\n").rfind("trace.csv:1:", 0), 0u);
  EXPECT_NE(trace_error("# nothing\n").find("no samples"), std::string::npos);
}

TEST(ScriptedDriver, PlaysBackTheTraceWithAStiffFoot) {
  ScriptedDriverParams p;
  p.pedal_trace = {{0.0, 0.0, 0.0}, {2.0, 0.5, 0.0}, {3.0, 0.0, 0.4}};
  ScriptedDriver d(p, VehicleParams{}, PedalParams{}, kDt);
  DriverObservation obs;
  obs.time_s = 1.0;
  EXPECT_DOUBLE_EQ(d.step(obs).foot.target_position, 0.25);
  EXPECT_EQ(d.output().foot.stiffness_Npm, 20000.0);
  obs.time_s = 3.0;
  EXPECT_DOUBLE_EQ(d.step(obs).brake, 0.4);
}

TEST(ScriptedDriver, FollowsASpeedSchedule) {
  ScriptedDriverParams p;
  p.kind = ScriptedDriverParams::Kind::SpeedSchedule;
  p.speed_schedule = {{0.0, 20.0}, {10.0, 25.0}};
  const VehicleParams v;
  ScriptedDriver d(p, v, PedalParams{}, kDt);
  DriverObservation obs;
  obs.time_s = 4.0;          // reference 22 m/s, slope 0.5 m/s^2
  obs.ego_speed_mps = 21.0;  // wanted: (22 - 21) / 2 + 0.5 = 1.0
  EXPECT_DOUBLE_EQ(d.step(obs).wanted_accel_mps2, 1.0);
  EXPECT_NEAR(d.output().foot.target_position, throttle_for_accel(v, 1.0, 21.0), 1e-12);
  ScriptedDriverParams empty;
  EXPECT_THROW(ScriptedDriver(empty, v, PedalParams{}, kDt), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::car

namespace satsim::car {
namespace {

TEST(ScriptedDriver, NumericSettingsAreCheckedByName) {
  EXPECT_EQ(scripted_check_error(a_schedule()), "");
  auto with = [](auto change) {
    ScriptedDriverParams p = a_schedule();
    change(p);
    return scripted_check_error(p);
  };
  // tau divides the speed error: 0 would make the wanted acceleration inf or NaN.
  EXPECT_EQ(with([](auto& p) { p.speed_time_constant_s = 0.0; }), "scripted.speed_time_constant_s is out of range");
  EXPECT_EQ(with([](auto& p) { p.speed_time_constant_s = std::nan(""); }),
            "scripted.speed_time_constant_s is out of range");
  EXPECT_EQ(with([](auto& p) { p.max_accel_mps2 = 0.0; }), "scripted.max_accel_mps2 is out of range");
  EXPECT_EQ(with([](auto& p) { p.foot_transfer_s = -0.1; }), "scripted.foot_transfer_s is out of range");
  EXPECT_EQ(with([](auto& p) { p.brake_margin_mps2 = INFINITY; }), "scripted.brake_margin_mps2 is out of range");
  EXPECT_EQ(with([](auto& p) { p.tracking_foot.stiffness_Npm = 0.0; }),
            "scripted.tracking_foot.stiffness_Npm is out of range");
  EXPECT_EQ(with([](auto& p) { p.tracking_foot.damping_Nspm = -1.0; }),
            "scripted.tracking_foot.damping_Nspm is out of range");
  EXPECT_EQ(with([](auto& p) { p.speed_schedule[1].speed_mps = 61.0; }), "scripted.speed_schedule.speed_mps is out of range");
  EXPECT_EQ(with([](auto& p) { p.speed_schedule[1].time_s = 0.0; }),
            "scripted.speed_schedule (non-empty, finite increasing times) is out of range");
  // The constructor runs the same check.
  ScriptedDriverParams zero_tau = a_schedule();
  zero_tau.speed_time_constant_s = 0.0;
  EXPECT_THROW(ScriptedDriver(zero_tau, VehicleParams{}, PedalParams{}, kDt), std::invalid_argument);
}

TEST(ScriptedDriver, PedalTraceValuesAreChecked) {
  ScriptedDriverParams p;
  p.pedal_trace = {{0.0, 0.2, 0.0}, {1.0, std::nan(""), 0.0}};
  EXPECT_EQ(scripted_check_error(p), "scripted.pedal_trace.pedal_position is out of range");
  p.pedal_trace[1] = {1.0, 0.2, 1.5};
  EXPECT_EQ(scripted_check_error(p), "scripted.pedal_trace.brake is out of range");
  p.pedal_trace = {{std::nan(""), 0.2, 0.0}};  // one sample: no neighbour to compare with
  EXPECT_EQ(scripted_check_error(p), "scripted.pedal_trace (non-empty, finite increasing times) is out of range");
  EXPECT_EQ(trace_error("nan,0.1\n"), "trace.csv:1:1: time_s: must be finite, got nan");
}

}  // namespace
}  // namespace satsim::car
