#include "sim/car/pedal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace satsim::car {
namespace {

constexpr double kDt = 1.0 / 120.0;

PedalState settle(const PedalParams& p, const FootCommand& foot, double haptic_N, double seconds,
                  PedalState s = {}) {
  const int steps = static_cast<int>(seconds / kDt);
  for (int i = 0; i < steps; ++i) pedal_step(p, s, foot, haptic_N, kDt);
  return s;
}

FootCommand pure_force(double force_N) { return {0.0, force_N, 0.0, 0.0}; }

TEST(Pedal, SpringIsPreloadPlusStiffnessTimesTravel) {
  const PedalParams p;
  EXPECT_DOUBLE_EQ(pedal_spring_force_N(p, 0.0), 20.0);
  EXPECT_NEAR(pedal_spring_force_N(p, 1.0), 39.998, 1e-9);  // 20 + 333.3 * 0.06
}

TEST(Pedal, StaticEquilibriumFootForceEqualsSpringPlusHaptic) {
  const PedalParams p;
  // 30 N on the pad, no haptic force: x = (30 - 20) / (333.3 * 0.06) = 0.50005.
  PedalState s = settle(p, pure_force(30.0), 0.0, 10.0);
  EXPECT_NEAR(s.position, 0.5000500050005, 1e-6);
  EXPECT_NEAR(pedal_spring_force_N(p, s.position) + 0.0, 30.0, 1e-6);
  // 35 N against a 10 N haptic force: x = (35 - 20 - 10) / 19.998 = 0.250025.
  s = settle(p, pure_force(35.0), 10.0, 10.0);
  EXPECT_NEAR(s.position, 0.25002500250025, 1e-6);
  EXPECT_NEAR(pedal_spring_force_N(p, s.position) + 10.0, 35.0, 1e-6);
  EXPECT_NEAR(s.velocity_per_s, 0.0, 1e-9);
}

TEST(Pedal, RelaxedFootYieldsToTheLargeHapticForce) {
  const PedalParams p;
  // A foot of 1200 N/m holding 0.6 (with the spring's force fed forward): 25 N of haptic
  // force moves the pad by 25 / (1200 + 333.3) N/m = 16.3 mm = 0.27175 of travel.
  const FootCommand foot{0.6, pedal_spring_force_N(p, 0.6), 1200.0, 40.0};
  PedalState s = settle(p, foot, 0.0, 5.0);
  EXPECT_NEAR(s.position, 0.6, 1e-9);
  s = settle(p, foot, 25.0, 5.0, s);
  EXPECT_NEAR(s.position, 0.6 - 0.27174503793560734, 1e-6);
  // The foot's extra effort: 1200 N/m * 16.3 mm = 19.565 N more than holding the spring at 0.6.
  EXPECT_NEAR(foot_force_N(p, foot, s) - pedal_spring_force_N(p, 0.6), 1200.0 * 0.06 * 0.27174503793560734, 1e-6);
}

TEST(Pedal, StiffFootStepResponseIsStableAndSettles) {
  const PedalParams p;
  for (double stiffness : {367.0, 1200.0, 6000.0, 20000.0}) {
    const FootCommand foot{0.8, pedal_spring_force_N(p, 0.8), stiffness, 2.0 * std::sqrt(stiffness) * 0.7};
    PedalState s;
    double peak = 0.0;
    for (int i = 0; i < 240; ++i) {
      pedal_step(p, s, foot, 0.0, kDt);
      ASSERT_TRUE(std::isfinite(s.position));
      peak = std::max(peak, s.position);
    }
    EXPECT_NEAR(s.position, 0.8, 1e-4) << stiffness;
    EXPECT_LT(peak, 0.8 + 0.1) << stiffness;  // overshoot of a damped mode, not a blow-up
  }
}

TEST(Pedal, EndStopsHoldAtZeroAndOne) {
  const PedalParams p;
  PedalState s = settle(p, pure_force(100.0), 0.0, 2.0);
  EXPECT_EQ(s.position, 1.0);
  EXPECT_EQ(s.velocity_per_s, 0.0);
  s = settle(p, pure_force(0.0), 0.0, 2.0, s);  // lifted foot: the preload returns it
  EXPECT_EQ(s.position, 0.0);
  EXPECT_EQ(s.velocity_per_s, 0.0);
  s = settle(p, pure_force(25.0), 10.0, 2.0, s);  // 25 N < 20 N preload + 10 N haptic: stays released
  EXPECT_EQ(s.position, 0.0);
}

TEST(Pedal, HapticActionsAndTheirRange) {
  const PedalParams p;
  EXPECT_EQ(pedal_haptic_force_N(p, 0), 0.0);
  EXPECT_EQ(pedal_haptic_force_N(p, 1), 10.0);
  EXPECT_EQ(pedal_haptic_force_N(p, 2), 25.0);
  EXPECT_THROW(pedal_haptic_force_N(p, 3), std::out_of_range);
  EXPECT_THROW(pedal_haptic_force_N(p, -1), std::out_of_range);
}

TEST(Pedal, ParamsAreChecked) {
  PedalParams p;
  p.substeps = 0;
  EXPECT_THROW(check_pedal_params(p), std::invalid_argument);
  p = PedalParams{};
  p.moving_mass_kg = 0.0;
  EXPECT_THROW(check_pedal_params(p), std::invalid_argument);
  EXPECT_NO_THROW(check_pedal_params(PedalParams{}));
}

}  // namespace
}  // namespace satsim::car
