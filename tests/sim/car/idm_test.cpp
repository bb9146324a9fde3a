#include "sim/car/idm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace satsim::car {
namespace {

TEST(Idm, FreeRoadAccelerationIsAAtRest) {
  const IdmParams p;
  EXPECT_DOUBLE_EQ(idm_free_accel_mps2(p, 0.0), 1.0);
  // A lead far away changes nothing measurable.
  EXPECT_NEAR(idm_accel_mps2(p, 0.0, 1e6, 0.0), 1.0, 1e-9);
}

TEST(Idm, FreeRoadAccelerationAtSpeed) {
  const IdmParams p;
  // a [1 - (20 / 33.3)^4] = 0.86988030
  EXPECT_NEAR(idm_free_accel_mps2(p, 20.0), 0.8698803014034567, 1e-12);
  EXPECT_NEAR(idm_free_accel_mps2(p, 33.3), 0.0, 1e-12);
}

TEST(Idm, InteractionTermByHand) {
  const IdmParams p;
  // v = 20, lead 18, gap 40: s* = 2 + 20*1.5 + 20*2 / (2 sqrt(1*1.5)) = 48.3299316;
  // accel = 0.8698803 - (48.3299316 / 40)^2 = -0.5899836.
  EXPECT_NEAR(idm_desired_gap_m(p, 20.0, 2.0), 48.329931618554525, 1e-9);
  EXPECT_NEAR(idm_accel_mps2(p, 20.0, 40.0, 18.0), -0.5899836300053912, 1e-9);
  // Opening gaps never shrink s* below s0 + max(0, ...).
  EXPECT_DOUBLE_EQ(idm_desired_gap_m(p, 20.0, -100.0), 2.0);
}

TEST(Idm, EquilibriumGap) {
  const IdmParams p;
  // s_e = (s0 + v T) / sqrt(1 - (v/v0)^4) = 32 / sqrt(0.8698803) = 34.30996
  EXPECT_NEAR(idm_equilibrium_gap_m(p, 20.0), 34.30996145705285, 1e-9);
  EXPECT_NEAR(idm_accel_mps2(p, 20.0, idm_equilibrium_gap_m(p, 20.0), 20.0), 0.0, 1e-12);
  IdmParams fast = p;
  fast.desired_speed_mps = 100.0;  // v << v0: s_e -> s0 + v T
  EXPECT_NEAR(idm_equilibrium_gap_m(fast, 20.0), 32.0, 0.03);
  EXPECT_TRUE(std::isinf(idm_equilibrium_gap_m(p, 40.0)));
}

TEST(Idm, ZeroGapIsGuarded) {
  const IdmParams p;
  const double a = idm_accel_mps2(p, 5.0, 0.0, 0.0);
  EXPECT_TRUE(std::isfinite(a));
  EXPECT_LT(a, -1000.0);
}

TEST(Idm, ParamsAreChecked) {
  IdmParams p;
  p.comfort_decel_mps2 = 0.0;
  EXPECT_THROW(check_idm_params(p), std::invalid_argument);
  EXPECT_NO_THROW(check_idm_params(IdmParams{}));
}

}  // namespace
}  // namespace satsim::car
