// sim/car/driver_synthetic.h: the synthetic driver's reaction delay, equilibrium, brake switch,
// glances, compensation of the haptic force, seeded noise and parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "sim/car/driver.h"
#include "sim/car/driver_synthetic.h"

namespace satsim::car {
namespace {

constexpr double kDt = 1.0 / 120.0;

SyntheticDriverParams quiet_driver(double delay_s) {
  SyntheticDriverParams p;
  p.reaction_delay_s = delay_s;
  p.gap_noise_rel_sd = 0.0;
  p.closing_speed_noise_sd_mps = 0.0;
  p.anticipate = false;
  return p;
}

// Steps of a driver behind a lead whose speed drops from 20 to 18 m/s at t = 5 s (the
// observation only; the ego is held at 20 m/s). Returns the first step whose wanted
// acceleration differs from the steady one.
int response_onset_step(double delay_s) {
  const SyntheticDriverParams p = quiet_driver(delay_s);
  SyntheticDriver d(p, VehicleParams{}, PedalParams{}, kDt);
  Rng rng(1);
  DriverObservation obs;
  obs.ego_speed_mps = 20.0;
  obs.lead_speed_mps = 20.0;
  obs.gap_m = idm_equilibrium_gap_m(p.idm, 20.0);
  const double steady = d.step(obs, true, rng).wanted_accel_mps2;
  EXPECT_NEAR(steady, 0.0, 1e-12);
  for (int i = 1; i < 2000; ++i) {
    obs.time_s = i * kDt;
    if (i >= 600) obs.lead_speed_mps = 18.0;
    if (d.step(obs, true, rng).wanted_accel_mps2 != steady) return i;
  }
  return -1;
}

TEST(SyntheticDriver, ResponseOnsetEqualsTheReactionDelay) {
  EXPECT_EQ(response_onset_step(0.0), 600);
  EXPECT_EQ(response_onset_step(1.0), 720);          // 1.0 s = 120 steps later
  EXPECT_EQ(response_onset_step(0.5), 660);
}

TEST(SyntheticDriver, HoldsTheCruiseThrottleAtEquilibrium) {
  const SyntheticDriverParams p = quiet_driver(1.0);
  const VehicleParams v;
  SyntheticDriver d(p, v, PedalParams{}, kDt);
  Rng rng(1);
  // The pedal already where the foot wants it: no position error for the compensation.
  DriverObservation obs{0.0, 20.0, 20.0, idm_equilibrium_gap_m(p.idm, 20.0), throttle_for_accel(v, 0.0, 20.0)};
  const DriverOutput& out = d.step(obs, true, rng);
  EXPECT_TRUE(out.foot_on_gas);
  EXPECT_NEAR(out.foot.target_position, throttle_for_accel(v, 0.0, 20.0), 1e-12);
  EXPECT_NEAR(out.foot.feedforward_N, pedal_spring_force_N(PedalParams{}, out.foot.target_position), 1e-12);
  EXPECT_EQ(out.foot.stiffness_Npm, 1200.0);  // relax mode by default
  EXPECT_EQ(out.brake, 0.0);
}

TEST(SyntheticDriver, SwitchesToTheBrakeAfterTheFootTransfer) {
  SyntheticDriver d(quiet_driver(0.0), VehicleParams{}, PedalParams{}, kDt);
  Rng rng(1);
  // Closing on a stopped car 20 m ahead at 20 m/s: IDM wants far more than coasting gives.
  DriverObservation obs{0.0, 20.0, 0.0, 20.0, 0.3};
  int off_both = 0;
  int step = 0;
  for (; step < 200; ++step) {
    const DriverOutput& out = d.step(obs, true, rng);
    if (out.brake > 0.0) break;
    EXPECT_FALSE(out.foot_on_gas);
    EXPECT_EQ(out.foot.stiffness_Npm, 0.0);  // foot lifted off the gas
    EXPECT_EQ(out.foot.feedforward_N, 0.0);
    ++off_both;
  }
  EXPECT_EQ(off_both, 54);  // 0.45 s with neither pedal pressed
  EXPECT_EQ(d.output().brake, 1.0);  // an emergency: full brake
}

TEST(SyntheticDriver, EyesOffHoldsTheFootCommand) {
  SyntheticDriver d(quiet_driver(0.0), VehicleParams{}, PedalParams{}, kDt);
  Rng rng(1);
  DriverObservation obs{0.0, 20.0, 20.0, 40.0, 0.3};
  const FootCommand before = d.step(obs, true, rng).foot;
  obs.gap_m = 25.0;  // the lead is suddenly closer, but the driver looks away
  obs.lead_speed_mps = 15.0;
  for (int i = 0; i < 100; ++i) {
    const DriverOutput& out = d.step(obs, false, rng);
    EXPECT_EQ(out.foot.target_position, before.target_position);
  }
  EXPECT_LT(d.step(obs, true, rng).wanted_accel_mps2, -1.0);  // eyes back: reacts
}

// A quiet driver on a free road at 20 m/s (the observation is held: the IDM keeps wanting
// 1 - (20/33.3)^4 = 0.87 m/s^2, a throttle deep enough that 25 N cannot push the pedal to
// its stop), stepped with the pedal dynamics under `force_N` for `seconds`.
struct FootAfter {
  double position;
  double target;
  double compensation_N;
};
FootAfter foot_after(SyntheticDriver& d, PedalState& pedal, double force_N, double seconds, bool eyes_on) {
  Rng rng(1);
  const PedalParams pp;
  DriverObservation obs{0.0, 20.0, 20.0, 1000.0, pedal.position};
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) {
    obs.pedal_position = pedal.position;
    pedal_step(pp, pedal, d.step(obs, eyes_on, rng).foot, force_N, kDt);
  }
  return {pedal.position, d.output().foot.target_position, d.compensation_N()};
}

TEST(SyntheticDriver, CompensatesASteadyForceWithItsTimeConstant) {
  SyntheticDriverParams p = quiet_driver(0.0);
  p.compensation_time_s = 1.5;
  SyntheticDriver d(p, VehicleParams{}, PedalParams{}, kDt);
  PedalState pedal;
  const FootAfter free = foot_after(d, pedal, 0.0, 2.0, true);  // settled without force
  ASSERT_GT(free.target, 0.3);  // 0.37: 25 N (0.27 of travel) leaves the pedal off its stop
  // 25 N from now on: after one time constant the push is 25 (1 - 1/e) = 15.8 N ...
  const FootAfter one_tau = foot_after(d, pedal, 25.0, 1.5, true);
  EXPECT_NEAR(one_tau.compensation_N, 15.8, 0.8);
  // ... after ten it is the force, and the pedal is back where the foot wants it.
  const FootAfter settled = foot_after(d, pedal, 25.0, 13.5, true);
  EXPECT_NEAR(settled.compensation_N, 25.0, 0.05);
  EXPECT_NEAR(settled.position, settled.target, 1e-3);
}

TEST(SyntheticDriver, DuringAGlanceTheFootYieldsByItsAdmittance) {
  SyntheticDriverParams p = quiet_driver(0.0);
  SyntheticDriver d(p, VehicleParams{}, PedalParams{}, kDt);
  PedalState pedal;
  const FootAfter before = foot_after(d, pedal, 0.0, 2.0, true);
  ASSERT_GT(before.target, 0.3);
  // Eyes off, and 25 N arrives: the push is held, so the pedal settles where the relaxed
  // foot (1200 N/m) and the spring (333 N/m) balance it, 25 / (1533.3 * 0.06) = 0.2717 of
  // travel shallower than before.
  const FootAfter glance = foot_after(d, pedal, 25.0, 1.0, false);
  EXPECT_NEAR(before.position - glance.position, 0.2717, 0.003);
  EXPECT_EQ(glance.compensation_N, before.compensation_N);
  EXPECT_EQ(glance.target, before.target);
}

TEST(SyntheticDriver, NoiseIsSeeded) {
  SyntheticDriverParams p = quiet_driver(0.3);
  p.gap_noise_rel_sd = 0.05;
  p.closing_speed_noise_sd_mps = 0.3;
  auto run = [&](std::uint64_t seed) {
    SyntheticDriver d(p, VehicleParams{}, PedalParams{}, kDt);
    Rng rng(seed);
    DriverObservation obs{0.0, 20.0, 20.0, 34.31, 0.3};
    double sum = 0.0;
    for (int i = 0; i < 600; ++i) sum += d.step(obs, true, rng).wanted_accel_mps2;
    return sum;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
  EXPECT_NE(run(5), 0.0);
}

TEST(SyntheticDriver, BadParamsAreRejectedBeforeUse) {
  SyntheticDriverParams p;
  p.reaction_delay_s = -1.0;
  EXPECT_THROW(SyntheticDriver(p, VehicleParams{}, PedalParams{}, kDt), std::invalid_argument);
  EXPECT_THROW(SyntheticDriver(SyntheticDriverParams{}, VehicleParams{}, PedalParams{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::car

namespace satsim::car {
namespace {

}  // namespace
}  // namespace satsim::car
