#include "sim/car/road_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/car/powertrain.h"
#include "tests/support/invalid_argument_of.h"

namespace satsim::car {
namespace {

constexpr double kDt = 1.0 / 120.0;

int steps_for(double seconds) { return static_cast<int>(std::lround(seconds / kDt)); }

// Both cars at `speed`, far apart so they do not interact.
RoadWorld apart(double speed_mps, const VehicleParams& v = {}) {
  WorldParams w;
  w.initial_speed_mps = speed_mps;
  w.initial_gap_m = 300.0;
  return RoadWorld(w, v, v);
}

TEST(RoadWorld, StartsAtTheRequestedPlacesAndTime) {
  WorldParams w;
  w.initial_gap_m = 40.0;
  w.initial_speed_mps = 25.0;
  const RoadWorld world(w, VehicleParams{}, VehicleParams{});
  EXPECT_NEAR(world.state(VehicleId::Ego).position_m, 0.0, 1e-6);
  EXPECT_NEAR(world.state(VehicleId::Lead).position_m, 40.0 + 4.7, 1e-5);
  EXPECT_NEAR(world.bumper_gap_m(), 40.0, 1e-5);
  EXPECT_NEAR(world.state(VehicleId::Ego).speed_mps, 25.0, 1e-6);
  EXPECT_EQ(world.step_count(), 0u);
  EXPECT_FALSE(world.chassis_contact());
}

TEST(RoadWorld, TimeIsStepCountTimesDt) {
  RoadWorld world = apart(10.0);
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_EQ(world.step_count(), 1000u);
  EXPECT_DOUBLE_EQ(world.time_s(), 1000.0 * kDt);
}

TEST(RoadWorld, SpawnsAtRideHeightWithoutSettling) {
  RoadWorld world = apart(0.0);
  for (int i = 0; i < steps_for(2.0); ++i) {
    world.step();
    ASSERT_LT(std::abs(world.state(VehicleId::Ego).speed_mps), 1e-4) << "step " << i;
  }
  EXPECT_NEAR(world.state(VehicleId::Ego).position_m, 0.0, 1e-4);
}

// m dv/dt = -(1/2 rho Cd A v^2 + Cr m g), integrated here by RK4 at dt / 10.
double coast_speed_ode(const VehicleParams& v, double v0, double seconds) {
  const auto decel = [&](double s) {
    return (0.5 * v.air_density_kgpm3 * v.drag_coefficient * v.frontal_area_m2 * s * s +
            v.rolling_resistance * v.mass_kg * 9.81) / v.mass_kg;
  };
  const double h = kDt / 10.0;
  double s = v0;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / h)); ++i) {
    const double k1 = -decel(s), k2 = -decel(s + 0.5 * h * k1), k3 = -decel(s + 0.5 * h * k2),
                 k4 = -decel(s + h * k3);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

TEST(RoadWorld, CoastingMatchesDragAndRollingResistance) {
  const VehicleParams v;
  RoadWorld world = apart(25.0, v);
  for (int i = 0; i < steps_for(10.0); ++i) world.step();
  const double expected = coast_speed_ode(v, 25.0, 10.0);  // 22.4034 m/s
  EXPECT_NEAR(expected, 22.4034, 1e-3);
  const double lost_sim = 25.0 - world.state(VehicleId::Ego).speed_mps;
  const double lost_ode = 25.0 - expected;
  EXPECT_NEAR(lost_sim, lost_ode, 0.05 * lost_ode);  // within 5 % of the 2.6 m/s lost
  EXPECT_NEAR(world.state(VehicleId::Ego).speed_mps, expected, 0.005);
}

TEST(RoadWorld, FullThrottleMatchesTheTorqueMap) {
  // 15 m/s is in second gear (alpha 25) until 20.5 m/s: after 0.5 s of squat settling,
  // compare 0.5 s of measured acceleration with (F_engine - drag - rolling) / m.
  const VehicleParams v;
  RoadWorld world = apart(15.0, v);
  world.set_controls(VehicleId::Ego, {1.0, 0.0});
  for (int i = 0; i < steps_for(0.5); ++i) world.step();
  const double v_start = world.state(VehicleId::Ego).speed_mps;
  double predicted_sum = 0.0;
  const int n = steps_for(0.5);
  for (int i = 0; i < n; ++i) {
    const double s = world.state(VehicleId::Ego).speed_mps;
    ASSERT_EQ(gear_for_speed(v.powertrain, s), 1u);
    predicted_sum += (engine_force_N(v.powertrain, 1.0, s) - resistance_force_N(v, s)) / v.mass_kg;
    world.step();
  }
  const double measured = (world.state(VehicleId::Ego).speed_mps - v_start) / (n * kDt);
  const double predicted = predicted_sum / n;
  // Mid-window, 17.1 m/s: (25 * 190 * (1 - 0.4 * (427.5/420 - 1)^2) - 134.7 - 157.0) / 1600.
  EXPECT_NEAR(predicted, 2.786, 0.01);
  EXPECT_NEAR(measured, predicted, 0.02 * predicted);
}

TEST(RoadWorld, BrakedCarStopsAndHoldsWithoutCreepingBack) {
  const VehicleParams v;
  RoadWorld world = apart(25.0, v);
  world.set_controls(VehicleId::Ego, {0.0, 1.0});
  int steps = 0;
  while (world.state(VehicleId::Ego).speed_mps > 0.0 && steps < steps_for(10.0)) {
    world.step();
    ++steps;
  }
  // 8 m/s^2 of brakes plus resistances: about 25 / 8.2 = 3.05 s and 25^2 / (2 * 8.2) = 38 m.
  EXPECT_NEAR(steps * kDt, 3.06, 0.05);
  const double stop_x = world.state(VehicleId::Ego).position_m;
  EXPECT_NEAR(stop_x, 38.25, 0.5);
  for (int i = 0; i < steps_for(10.0); ++i) {
    world.step();
    const VehicleState s = world.state(VehicleId::Ego);
    ASSERT_GE(s.speed_mps, 0.0) << "step " << i;
    ASSERT_LT(s.speed_mps, 0.01) << "step " << i;
    ASSERT_GT(s.position_m, stop_x - 1e-3) << "step " << i;
  }
  EXPECT_NEAR(world.state(VehicleId::Ego).position_m, stop_x, 1e-3);
}

TEST(RoadWorld, HalfBrakeGivesHalfTheDeceleration) {
  const VehicleParams v;
  RoadWorld world = apart(25.0, v);
  world.set_controls(VehicleId::Ego, {0.7, 0.5});  // the brake overrides the throttle
  for (int i = 0; i < steps_for(0.5); ++i) world.step();
  const double v0 = world.state(VehicleId::Ego).speed_mps;
  for (int i = 0; i < steps_for(1.0); ++i) world.step();
  const double decel = v0 - world.state(VehicleId::Ego).speed_mps;
  const double mid = v0 - 0.5 * decel;
  EXPECT_NEAR(decel, 4.0 + engine_braking_decel_mps2(v, mid), 0.02);
}

TEST(RoadWorld, CoastsToRestAndStaysThere) {
  RoadWorld world = apart(0.5);
  for (int i = 0; i < steps_for(30.0); ++i) {
    world.step();
    ASSERT_GE(world.state(VehicleId::Ego).speed_mps, 0.0) << "step " << i;
  }
  EXPECT_EQ(world.state(VehicleId::Ego).speed_mps, 0.0);
}

TEST(RoadWorld, LongDriveStaysFiniteAndPositionsAgreeWithSpeeds) {
  // 600 s at about 25-30 m/s is 17 km: the rebasing keeps Bullet's floats small, so the
  // reported positions still agree with the reported speeds summed step by step. Bullet
  // moves a body with its velocity after the applied forces (drag, rolling) and before the
  // tyre impulses, so each step's displacement is (v - a_resist * dt) * dt.
  const VehicleParams v;
  WorldParams w;
  RoadWorld world(w, v, v);
  double distance_lead = 0.0, distance_ego = 0.0;
  const double x0_lead = world.state(VehicleId::Lead).position_m;
  const auto displacement = [&](double speed) {
    return (speed - resistance_force_N(v, speed) / v.mass_kg * kDt) * kDt;
  };
  for (int i = 0; i < steps_for(600.0); ++i) {
    const double t = world.time_s();
    // Lead: throttle that oscillates with a 40 s period; ego: proportional gap keeping.
    world.set_controls(VehicleId::Lead, {0.2 + 0.15 * std::sin(t * 2.0 * 3.14159265358979 / 40.0), 0.0});
    const double gap_error = world.bumper_gap_m() - 40.0;
    const double u = 0.15 + 0.02 * gap_error;
    world.set_controls(VehicleId::Ego, u >= 0.0 ? VehicleControls{std::min(u, 1.0), 0.0}
                                                : VehicleControls{0.0, std::min(-u, 1.0)});
    distance_lead += displacement(world.state(VehicleId::Lead).speed_mps);
    distance_ego += displacement(world.state(VehicleId::Ego).speed_mps);
    world.step();
    const VehicleState lead = world.state(VehicleId::Lead);
    const VehicleState ego = world.state(VehicleId::Ego);
    ASSERT_TRUE(std::isfinite(lead.position_m) && std::isfinite(lead.speed_mps) && std::isfinite(lead.accel_mps2));
    ASSERT_TRUE(std::isfinite(ego.position_m) && std::isfinite(ego.speed_mps) && std::isfinite(ego.accel_mps2));
    ASSERT_FALSE(world.chassis_contact());
  }
  const double travelled = world.state(VehicleId::Lead).position_m - x0_lead;
  EXPECT_GT(travelled, 15000.0);
  // Without rebasing, floats at 17 km have a 2 mm spacing: metres of error by now.
  EXPECT_NEAR(travelled, distance_lead, 0.05);  // 3.5 mm today; 0.29 m without rebasing
  EXPECT_NEAR(world.state(VehicleId::Ego).position_m, distance_ego, 0.05);
  EXPECT_NEAR(world.bumper_gap_m(), 40.0, 15.0);
}

// Lead parked with its brake on 20 m ahead; ego at 10 m/s and full throttle.
RoadWorld crash_setup(CollisionResponse response) {
  WorldParams w;
  w.initial_gap_m = 20.0;
  w.initial_speed_mps = 0.0;
  w.on_collision = response;
  w.reset_gap_m = 30.0;
  RoadWorld world(w, VehicleParams{}, VehicleParams{});
  world.set_controls(VehicleId::Lead, {0.0, 1.0});
  world.set_controls(VehicleId::Ego, {1.0, 0.0});
  return world;
}

TEST(RoadWorld, CollisionEndsTheEpisode) {
  RoadWorld world = crash_setup(CollisionResponse::EndEpisode);
  int steps = 0;
  while (!world.ended() && steps < steps_for(20.0)) {
    world.step();
    ++steps;
    if (!world.ended()) {
      ASSERT_FALSE(world.collision_this_step());
    }
  }
  ASSERT_TRUE(world.ended());
  EXPECT_TRUE(world.collision_this_step());
  EXPECT_TRUE(world.chassis_contact());
  EXPECT_EQ(world.collision_count(), 1u);
  // Contact is reported within a step of the bumpers meeting (ego closes at ~0.1 m a step).
  EXPECT_NEAR(world.bumper_gap_m(), 0.0, 0.15);
  // The same 20 m from rest on the torque map, integrated here: about 3.3 s.
  double x = 0.0, speed = 0.0, t = 0.0;
  const VehicleParams v;
  while (x < 20.0) {
    speed += (engine_force_N(v.powertrain, 1.0, speed) - resistance_force_N(v, speed)) / v.mass_kg * kDt;
    x += speed * kDt;
    t += kDt;
  }
  EXPECT_NEAR(t, 3.3, 0.1);
  EXPECT_NEAR(world.time_s(), t, 0.05);
  EXPECT_THROW(world.step(), std::logic_error);
}

TEST(RoadWorld, CollisionResetsTheGapAndContinues) {
  RoadWorld world = crash_setup(CollisionResponse::ResetGap);
  while (!world.collision_this_step() && world.time_s() < 20.0) world.step();
  ASSERT_TRUE(world.collision_this_step());
  EXPECT_FALSE(world.ended());
  EXPECT_FALSE(world.chassis_contact());
  EXPECT_EQ(world.collision_count(), 1u);
  EXPECT_NEAR(world.bumper_gap_m(), 30.0, 1e-3);
  EXPECT_NEAR(world.state(VehicleId::Ego).speed_mps, world.state(VehicleId::Lead).speed_mps, 1e-3);
  const double t_reset = world.time_s();
  world.step();
  EXPECT_FALSE(world.collision_this_step());
  EXPECT_NEAR(world.bumper_gap_m(), 30.0, 0.05);
  // Still on full throttle: it crashes again, and again the gap is reset.
  while (world.collision_count() < 2 && world.time_s() < t_reset + 20.0) world.step();
  EXPECT_EQ(world.collision_count(), 2u);
  EXPECT_NEAR(world.bumper_gap_m(), 30.0, 1e-3);
}

TEST(RoadWorld, ExplicitResetGapPlacesEgoBehindLead) {
  RoadWorld world = apart(20.0);
  for (int i = 0; i < 100; ++i) world.step();
  world.reset_gap(12.5);
  EXPECT_NEAR(world.bumper_gap_m(), 12.5, 1e-3);
  EXPECT_NEAR(world.state(VehicleId::Ego).speed_mps, world.state(VehicleId::Lead).speed_mps, 1e-4);
  EXPECT_THROW(world.reset_gap(0.0), std::invalid_argument);
}

TEST(RoadWorld, CollisionResponseNamesRoundTrip) {
  EXPECT_EQ(parse_collision_response("end_episode"), CollisionResponse::EndEpisode);
  EXPECT_EQ(parse_collision_response("reset_gap"), CollisionResponse::ResetGap);
  EXPECT_EQ(parse_collision_response("ResetGap"), std::nullopt);
  EXPECT_STREQ(to_string(CollisionResponse::ResetGap), "reset_gap");
  EXPECT_STREQ(to_string(CollisionResponse::EndEpisode), "end_episode");
}

TEST(RoadWorld, ValidationNamesTheField) {
  WorldParams w;
  w.dt_s = 0.0;
  EXPECT_EQ(test::invalid_argument_of([&] { validate(w); }), "world.dt_s: must be in (0, 0.05]");
  w = WorldParams{};
  w.reset_gap_m = -1.0;
  EXPECT_EQ(test::invalid_argument_of([&] { validate(w, "scenario.world."); }),
            "scenario.world.reset_gap_m: must be in (0, 500]");
  VehicleParams bad;
  bad.tyre_friction = 0.0;
  EXPECT_EQ(test::invalid_argument_of([&] { RoadWorld(WorldParams{}, VehicleParams{}, bad); }),
            "ego.tyre_friction: must be in (0, 3]");
}

}  // namespace
}  // namespace satsim::car
