// sim/car/driver.h: the powertrain inversions a driver model acts through, the foot's move
// between the pedals and the foot admittance's ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/car/driver.h"
#include "sim/car/driver_synthetic.h"

namespace satsim::car {
namespace {

constexpr double kDt = 1.0 / 120.0;

TEST(DriverPowertrain, ThrottleInversionGivesTheWantedAcceleration) {
  const VehicleParams v;
  for (double speed : {2.0, 10.0, 20.0, 30.0}) {
    for (double accel : {0.0, 0.3, 0.8}) {
      const double u = throttle_for_accel(v, accel, speed);
      ASSERT_GT(u, 0.0);
      ASSERT_LT(u, 1.0);
      const double net_N = engine_force_N(v.powertrain, u, speed) - resistance_force_N(v, speed);
      EXPECT_NEAR(net_N / v.mass_kg, accel, 1e-9) << speed << " " << accel;
    }
  }
  EXPECT_EQ(throttle_for_accel(v, 50.0, 20.0), 1.0);   // beyond full throttle
  EXPECT_EQ(throttle_for_accel(v, -2.0, 20.0), 0.0);   // more than coasting gives
}

TEST(DriverPowertrain, BrakeForDecelerationBeyondCoasting) {
  const VehicleParams v;
  const double coast = engine_braking_decel_mps2(v, 20.0);
  EXPECT_NEAR(brake_for_accel(v, -3.0, 20.0), (3.0 - coast) / 8.0, 1e-12);
  EXPECT_EQ(brake_for_accel(v, -0.5 * coast, 20.0), 0.0);
  EXPECT_EQ(brake_for_accel(v, -100.0, 20.0), 1.0);
}

TEST(FootPlacement, TransferTakesTheTransferTime) {
  FootPlacement f(0.45, 0.15);
  f.decide(-0.1, 0.3);  // inside coasting: stays on the gas
  EXPECT_EQ(f.where(), FootPlacement::Where::Gas);
  f.decide(-2.0, 0.3);
  EXPECT_EQ(f.where(), FootPlacement::Where::ToBrake);
  int steps = 0;
  while (f.where() == FootPlacement::Where::ToBrake) {
    f.advance(kDt);
    ++steps;
  }
  EXPECT_EQ(steps, 54);  // 0.45 s * 120 /s
  EXPECT_EQ(f.where(), FootPlacement::Where::Brake);
  f.decide(-0.3, 0.3);  // within the margin: stays on the brake
  EXPECT_EQ(f.where(), FootPlacement::Where::Brake);
  f.decide(0.5, 0.3);
  EXPECT_EQ(f.where(), FootPlacement::Where::ToGas);
}

TEST(FootAdmittance, StiffnessAndDampingRanges) {
  EXPECT_NO_THROW(check_foot_admittance({20000.0, 250.0}, "foot"));
  EXPECT_NO_THROW(check_foot_admittance({1e5, 0.0}, "foot"));
  EXPECT_THROW(check_foot_admittance({0.0, 40.0}, "foot"), std::invalid_argument);
  EXPECT_THROW(check_foot_admittance({1.1e5, 40.0}, "foot"), std::invalid_argument);
  EXPECT_THROW(check_foot_admittance({1200.0, 1.1e4}, "foot"), std::invalid_argument);
  EXPECT_THROW(check_foot_admittance({INFINITY, 40.0}, "foot"), std::invalid_argument);
  SyntheticDriverParams p;
  p.foot.resist.stiffness_Npm = -1.0;
  try {
    check_synthetic_driver_params(p);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "driver.foot.resist.stiffness_Npm is out of range");
  }
  p = SyntheticDriverParams{};
  p.closing_speed_noise_sd_mps = INFINITY;  // passed ">= 0" before and made the percept NaN
  EXPECT_THROW(check_synthetic_driver_params(p), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::car
