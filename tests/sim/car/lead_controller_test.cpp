#include "sim/car/lead_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/car/road_world.h"

namespace satsim::car {
namespace {

struct Tracking {
  double max_error_mps = 0.0;   // after the first settle_s
  double rms_error_mps = 0.0;
  double min_speed_mps = 1e9;
  double max_stopped_speed_mps = 0.0;  // while the target is 0
};

// The lead follows `profile` for `seconds`; the ego parks 300 m behind with its brake on.
Tracking track(const LeadProfile& profile, double seconds, double settle_s = 5.0) {
  WorldParams w;
  w.initial_speed_mps = profile.target_speed_mps(0.0);
  w.initial_gap_m = 300.0;
  const VehicleParams v;
  RoadWorld world(w, v, v);
  LeadController controller(LeadControllerParams{}, v, w.dt_s);
  world.set_controls(VehicleId::Ego, {0.0, 1.0});
  Tracking out;
  double sum_sq = 0.0;
  int n = 0;
  const int steps = static_cast<int>(std::lround(seconds / w.dt_s));
  for (int i = 0; i < steps; ++i) {
    world.set_controls(VehicleId::Lead, controller.control(profile, world.time_s(), world.state(VehicleId::Lead)));
    world.step();
    const double t = world.time_s();
    const double speed = world.state(VehicleId::Lead).speed_mps;
    const double target = profile.target_speed_mps(t);
    out.min_speed_mps = std::min(out.min_speed_mps, speed);
    if (target == 0.0 && profile.target_speed_mps(t - 1.0) == 0.0)
      out.max_stopped_speed_mps = std::max(out.max_stopped_speed_mps, std::abs(speed));
    if (t < settle_s) continue;
    out.max_error_mps = std::max(out.max_error_mps, std::abs(speed - target));
    sum_sq += (speed - target) * (speed - target);
    ++n;
  }
  out.rms_error_mps = std::sqrt(sum_sq / std::max(1, n));
  return out;
}

TEST(LeadController, HoldsAConstantSpeed) {
  const Tracking r = track(LeadProfile::constant(25.0), 120.0);
  EXPECT_LT(r.max_error_mps, 0.005);
}

TEST(LeadController, ReachesANewConstantSpeed) {
  // Start at 15 m/s towards 25: full throttle until close, then settled within 0.02 m/s.
  const LeadProfile p = LeadProfile::schedule({{0.0, 15.0}, {0.01, 25.0}});
  const Tracking r = track(p, 60.0, 20.0);
  EXPECT_LT(r.max_error_mps, 0.02);
}

TEST(LeadController, TracksAScheduleOfRamps) {
  const LeadProfile p = LeadProfile::schedule({{0.0, 20.0}, {10.0, 20.0}, {20.0, 28.0}, {40.0, 28.0},
                                               {46.0, 10.0}, {60.0, 10.0}, {70.0, 20.0}});
  const Tracking r = track(p, 90.0);
  EXPECT_LT(r.max_error_mps, 0.08);  // measured 0.021, at the corners of the ramps
  EXPECT_LT(r.rms_error_mps, 0.01);
}

TEST(LeadController, TracksASinusoid) {
  const Tracking r = track(LeadProfile::sinusoid({25.0, 3.0, 30.0, 0.0}), 120.0);
  EXPECT_LT(r.max_error_mps, 0.01);  // measured 0.0003
}

TEST(LeadController, TracksStopAndGoAndHoldsAtRest) {
  const Tracking r = track(LeadProfile::stop_and_go(StopAndGoParams{}), 130.0);
  EXPECT_LT(r.max_error_mps, 0.06);  // measured 0.017
  EXPECT_LT(r.rms_error_mps, 0.01);
  EXPECT_GE(r.min_speed_mps, 0.0);               // never rolls backwards
  EXPECT_EQ(r.max_stopped_speed_mps, 0.0);       // held still at every stop
}

TEST(LeadController, TracksRandomBrakingEvents) {
  Rng rng(2024);
  const Tracking r = track(LeadProfile::random_braking(RandomBrakingParams{}, rng), 300.0);
  EXPECT_LT(r.max_error_mps, 0.15);  // measured 0.048, at the onset of 6 m/s^2 braking
  EXPECT_LT(r.rms_error_mps, 0.02);
  EXPECT_GE(r.min_speed_mps, 0.0);
}

TEST(LeadController, TracksARecordedTrace) {
  const LeadProfile p =
      LeadProfile::parse_trace("0,22\n10,22\n12,24\n20,19\n25,19\n30,26\n45,26\n", "inline.csv");
  const Tracking r = track(p, 60.0);
  EXPECT_LT(r.max_error_mps, 0.05);  // measured 0.012
}

TEST(LeadController, BrakesWhenFarTooFastAndThrottlesWhenSlow) {
  const VehicleParams v;
  LeadController c(LeadControllerParams{}, v, 1.0 / 120.0);
  const LeadProfile p = LeadProfile::constant(20.0);
  const VehicleControls fast = c.control(p, 0.0, {0.0, 30.0, 0.0});
  EXPECT_EQ(fast.throttle, 0.0);
  EXPECT_GT(fast.brake, 0.0);
  c.reset();
  const VehicleControls slow = c.control(p, 0.0, {0.0, 10.0, 0.0});
  EXPECT_GT(slow.throttle, 0.0);
  EXPECT_EQ(slow.brake, 0.0);
  // At the target, the feed-forward alone covers drag and rolling: throttle = resistance / F(1).
  c.reset();
  const VehicleControls steady = c.control(p, 0.0, {0.0, 20.0, 0.0});
  EXPECT_NEAR(steady.throttle, resistance_force_N(v, 20.0) / engine_force_N(v.powertrain, 1.0, 20.0), 1e-9);
}

TEST(LeadController, ValidationNamesTheField) {
  LeadControllerParams p;
  p.kp_per_s = 0.0;
  try {
    validate(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "lead.controller.kp_per_s: must be in (0, 20]");
  }
}

}  // namespace
}  // namespace satsim::car
