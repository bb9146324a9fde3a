#include "sim/car/powertrain.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/car/vehicle_params.h"
#include "tests/support/invalid_argument_of.h"

namespace satsim::car {
namespace {

TEST(Powertrain, TorqueMapAtHandPickedEngineSpeeds) {
  const PowertrainParams p;
  EXPECT_DOUBLE_EQ(engine_torque_Nm(p, 420.0), 190.0);         // peak
  EXPECT_DOUBLE_EQ(engine_torque_Nm(p, 0.0), 190.0 * 0.6);     // 1 - 0.4 * 1
  EXPECT_DOUBLE_EQ(engine_torque_Nm(p, 840.0), 190.0 * 0.6);   // symmetric about wm
  EXPECT_DOUBLE_EQ(engine_torque_Nm(p, 1200.0), 0.0);          // 1 - 0.4 * 1.857^2 < 0: clipped
}

TEST(Powertrain, GearKeepsEngineClosestToPeakTorqueSpeed) {
  const PowertrainParams p;
  EXPECT_EQ(gear_for_speed(p, 0.0), 0u);     // all gears tie at 0 rad/s: first gear
  EXPECT_EQ(gear_for_speed(p, -3.0), 0u);
  // The 1-2 shift is where 40 v - 420 = 420 - 25 v: v = 840 / 65 = 12.92 m/s.
  EXPECT_EQ(gear_for_speed(p, 12.9), 0u);
  EXPECT_EQ(gear_for_speed(p, 12.95), 1u);
  EXPECT_EQ(gear_for_speed(p, 20.0), 1u);    // 500 rad/s beats 320 rad/s
  EXPECT_EQ(gear_for_speed(p, 25.0), 2u);    // 16 * 25 = 400 rad/s
  EXPECT_EQ(gear_for_speed(p, 40.0), 4u);    // 10 * 40 = 400 rad/s
}

TEST(Powertrain, EngineForceAtHandPickedPoints) {
  const PowertrainParams p;
  // 25 m/s, third gear (16): 16 * 190 * (1 - 0.4 * (400/420 - 1)^2) = 3037.24 N.
  EXPECT_NEAR(engine_force_N(p, 1.0, 25.0), 3037.24, 0.01);
  EXPECT_NEAR(engine_force_N(p, 0.5, 25.0), 0.5 * 3037.24, 0.01);  // linear in throttle
  // Standstill, first gear: 40 * 114 = 4560 N.
  EXPECT_DOUBLE_EQ(engine_force_N(p, 1.0, 0.0), 4560.0);
  EXPECT_DOUBLE_EQ(engine_force_N(p, 0.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(engine_force_N(p, 2.0, 0.0), 4560.0);   // throttle clamped to 1
  EXPECT_DOUBLE_EQ(engine_force_N(p, -1.0, 0.0), 0.0);
}

TEST(Powertrain, ResistanceAndCoastDecelAt25mps) {
  const VehicleParams v;
  EXPECT_NEAR(drag_force_N(v, 25.0), 0.5 * 1.2 * 0.32 * 2.4 * 625.0, 1e-9);  // 288 N
  EXPECT_NEAR(drag_force_N(v, -25.0), -288.0, 1e-9);
  EXPECT_NEAR(rolling_resistance_N(v, 25.0), 0.01 * 1600.0 * 9.81, 1e-9);    // 156.96 N
  EXPECT_DOUBLE_EQ(rolling_resistance_N(v, 0.0), 0.0);
  EXPECT_NEAR(engine_braking_decel_mps2(v, 25.0), (288.0 + 156.96) / 1600.0, 1e-12);
  EXPECT_DOUBLE_EQ(engine_braking_decel_mps2(v, 0.0), 0.0);
}

TEST(Powertrain, BrakeDecelIsLinearAndClamped) {
  const PowertrainParams p;
  EXPECT_DOUBLE_EQ(brake_decel_mps2(p, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(brake_decel_mps2(p, 1.5), 8.0);
  EXPECT_DOUBLE_EQ(brake_decel_mps2(p, -1.0), 0.0);
}

TEST(Powertrain, ValidationNamesTheField) {
  PowertrainParams p;
  p.beta = 1.5;
  EXPECT_EQ(test::invalid_argument_of([&] { validate(p); }), "powertrain.beta: must be in [0, 1)");
  p = PowertrainParams{};
  p.gear_ratios_radpm[2] = 30.0;
  EXPECT_EQ(test::invalid_argument_of([&] { validate(p); }),
            "powertrain.gear_ratios_radpm[2]: must be below the previous gear's");
  EXPECT_NO_THROW(validate(PowertrainParams{}));
}

}  // namespace
}  // namespace satsim::car
