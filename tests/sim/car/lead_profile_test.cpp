#include "sim/car/lead_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/input_error.h"

namespace satsim::car {
namespace {

std::string input_error_text(std::string_view csv) {
  try {
    LeadProfile::parse_trace(csv, "trace.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(LeadProfile, ConstantIsConstant) {
  const LeadProfile p = LeadProfile::constant(20.0);
  EXPECT_EQ(p.kind(), LeadProfile::Kind::Constant);
  for (double t : {-5.0, 0.0, 17.3, 1e5}) {
    EXPECT_DOUBLE_EQ(p.target_speed_mps(t), 20.0);
    EXPECT_DOUBLE_EQ(p.target_accel_mps2(t), 0.0);
  }
  EXPECT_THROW(LeadProfile::constant(-1.0), std::invalid_argument);
}

TEST(LeadProfile, ScheduleInterpolatesLinearlyAndHoldsAtTheEnds) {
  const LeadProfile p = LeadProfile::schedule({{0.0, 10.0}, {10.0, 20.0}, {20.0, 20.0}, {24.0, 0.0}});
  EXPECT_DOUBLE_EQ(p.target_speed_mps(-1.0), 10.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(0.0), 10.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(5.0), 15.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(5.0), 1.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(10.0), 20.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(15.0), 20.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(15.0), 0.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(23.0), 5.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(23.0), -5.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(30.0), 0.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(30.0), 0.0);
}

TEST(LeadProfile, ScheduleRejectsBadKnotsNamingThem) {
  try {
    LeadProfile::schedule({{0.0, 10.0}, {0.0, 12.0}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "lead.schedule[1].time_s: must be after the previous knot's");
  }
  EXPECT_THROW(LeadProfile::schedule({}), std::invalid_argument);
  EXPECT_THROW(LeadProfile::schedule({{0.0, -1.0}}), std::invalid_argument);
}

TEST(LeadProfile, SinusoidAtQuarterPeriods) {
  const LeadProfile p = LeadProfile::sinusoid({25.0, 3.0, 30.0, 0.0});
  EXPECT_DOUBLE_EQ(p.target_speed_mps(0.0), 25.0);
  EXPECT_NEAR(p.target_speed_mps(7.5), 28.0, 1e-12);
  EXPECT_NEAR(p.target_speed_mps(22.5), 22.0, 1e-12);
  EXPECT_NEAR(p.target_accel_mps2(0.0), 3.0 * 2.0 * M_PI / 30.0, 1e-12);  // 0.628 m/s^2
  EXPECT_NEAR(p.target_accel_mps2(7.5), 0.0, 1e-12);
  EXPECT_TRUE(p.knots().empty());
  try {
    LeadProfile::sinusoid({2.0, 3.0, 30.0, 0.0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "lead.sinusoid.amplitude_mps: must be in [0, mean_speed_mps]");
  }
}

TEST(LeadProfile, StopAndGoCycle) {
  // 15 m/s for 20 s, -2 m/s^2 for 7.5 s, stopped 5 s, +1.5 m/s^2 for 10 s: a 42.5 s cycle.
  const LeadProfile p = LeadProfile::stop_and_go(StopAndGoParams{});
  EXPECT_DOUBLE_EQ(p.target_speed_mps(10.0), 15.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(23.75), 7.5);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(23.75), -2.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(28.0), 0.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(32.0), 0.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(37.5), 7.5);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(37.5), 1.5);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(45.0), 15.0);
  EXPECT_NEAR(p.target_speed_mps(42.5 + 23.75), 7.5, 1e-9);        // second cycle
  EXPECT_NEAR(p.target_speed_mps(80 * 42.5 + 37.5), 7.5, 1e-9);    // 81st cycle, still on the grid
}

TEST(LeadProfile, RandomBrakingFollowsItsDraws) {
  // Replays the documented draw order: per event interval, deceleration, duration.
  const RandomBrakingParams params;
  Rng rng(42);
  const LeadProfile p = LeadProfile::random_braking(params, rng);
  Rng replay(42);
  const double t1 = replay.uniform(15.0, 45.0);
  const double decel = replay.uniform(1.0, 6.0);
  const double duration = replay.uniform(1.0, 4.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(0.5 * t1), 25.0);
  EXPECT_NEAR(p.target_speed_mps(t1 + 0.5), 25.0 - 0.5 * decel, 1e-9);
  EXPECT_NEAR(p.target_accel_mps2(t1 + 0.5), -decel, 1e-9);
  const double v_low = std::max(0.0, 25.0 - decel * duration);
  const double recovered = t1 + duration + (25.0 - v_low) / 1.0;
  EXPECT_NEAR(p.target_speed_mps(recovered - 1.0), 24.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(recovered - 1.0), 1.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(recovered + 0.5), 25.0);
}

TEST(LeadProfile, RandomBrakingStaysInsideItsRanges) {
  const RandomBrakingParams params;
  Rng rng(7);
  const LeadProfile p = LeadProfile::random_braking(params, rng);
  int events = 0;
  const auto& k = p.knots();
  for (std::size_t i = 1; i < k.size(); ++i) {
    ASSERT_GT(k[i].time_s, k[i - 1].time_s);
    ASSERT_GE(k[i].speed_mps, 0.0);
    ASSERT_LE(k[i].speed_mps, 25.0);
    const double slope = (k[i].speed_mps - k[i - 1].speed_mps) / (k[i].time_s - k[i - 1].time_s);
    if (slope < 0.0) {
      ++events;
      ASSERT_GE(-slope, 1.0 - 1e-9);
      ASSERT_LE(-slope, 6.0 + 1e-9);
    } else if (slope > 0.0) {
      ASSERT_NEAR(slope, 1.0, 1e-9);
    }
  }
  // One event per 30 s of quiet plus about 10 s of braking and recovery: about 90 in an hour.
  EXPECT_GT(events, 60);
  EXPECT_LT(events, 130);
  Rng same(7);
  EXPECT_EQ(LeadProfile::random_braking(params, same).knots().size(), k.size());
  Rng other(8);
  EXPECT_NE(LeadProfile::random_braking(params, other).knots()[1].time_s, k[1].time_s);
}

TEST(LeadProfile, RecordedTraceParsesAndInterpolates) {
  const LeadProfile p =
      LeadProfile::parse_trace("time_s,speed_mps\n# a comment\n0,10\n\n1.0, 12.0\r\n3,12\n", "trace.csv");
  EXPECT_EQ(p.kind(), LeadProfile::Kind::RecordedTrace);
  ASSERT_EQ(p.knots().size(), 3u);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(0.5), 11.0);
  EXPECT_DOUBLE_EQ(p.target_accel_mps2(0.5), 2.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(2.0), 12.0);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(9.0), 12.0);
}

TEST(LeadProfile, RecordedTraceBadLinesGiveFileLineColumn) {
  EXPECT_EQ(input_error_text("time_s,speed_mps\n0,10\n1,abc\n"),
            "trace.csv:3:3: speed_mps: not a finite number: \"abc\"");
  EXPECT_EQ(input_error_text("0,10\nx1,12\n"), "trace.csv:2:1: time_s: not a finite number: \"x1\"");
  EXPECT_EQ(input_error_text("0,10\n2,11\n2,12\n"), "trace.csv:3:1: time_s: must increase, got 2 after 2");
  EXPECT_EQ(input_error_text("0,10\n1,-3\n"), "trace.csv:2:3: speed_mps: must be >= 0, got -3");
  EXPECT_EQ(input_error_text("0,10\n1\n"),
            "trace.csv:2: expected 2 comma-separated fields (time_s,speed_mps), got \"1\"");
  EXPECT_EQ(input_error_text("0,10,3\n"),
            "trace.csv:1: expected 2 comma-separated fields (time_s,speed_mps), got \"0,10,3\"");
  EXPECT_EQ(input_error_text("0,inf\n"), "trace.csv:1:3: speed_mps: not a finite number: \"inf\"");
  EXPECT_EQ(input_error_text("time_s,speed_mps\n# nothing\n"),
            "trace.csv: no data rows (expected time_s,speed_mps)");
}

TEST(LeadProfile, RecordedTraceFromFile) {
  const auto path = std::filesystem::temp_directory_path() / "satsim_lead_profile_test_trace.csv";
  {
    std::ofstream f(path);
    f << "time_s,speed_mps\n0,5\n10,15\n";
  }
  const LeadProfile p = LeadProfile::recorded_trace(path);
  EXPECT_DOUBLE_EQ(p.target_speed_mps(2.5), 7.5);
  std::filesystem::remove(path);
  EXPECT_THROW(LeadProfile::recorded_trace(path), InputError);
}

}  // namespace
}  // namespace satsim::car
