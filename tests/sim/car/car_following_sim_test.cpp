#include "sim/car/car_following_sim.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/car/step_log.h"

namespace satsim::car {
namespace {

SyntheticDriverParams quiet_driver(double delay_s) {
  SyntheticDriverParams p;
  p.reaction_delay_s = delay_s;
  p.gap_noise_rel_sd = 0.0;
  p.closing_speed_noise_sd_mps = 0.0;
  return p;
}

CarFollowingParams params_at(double speed_mps, double gap_m) {
  CarFollowingParams p;
  p.world.initial_speed_mps = speed_mps;
  p.world.initial_gap_m = gap_m;
  return p;
}

TEST(CarFollowingSim, SettlesAtTheIdmEquilibriumGap) {
  // Constant 20 m/s lead, delay and noise off, v0 = 100 m/s so (v/v0)^4 = 0.0016 and the
  // IDM equilibrium is s0 + v T = 2 + 20 * 1.5 = 32 m (exactly 32.026 m).
  SyntheticDriverParams d = quiet_driver(0.0);
  d.idm.desired_speed_mps = 100.0;
  CarFollowingSim sim(params_at(20.0, 40.0), LeadProfile::constant(20.0), d);
  for (int i = 0; i < 120 * 120; ++i) sim.step();
  const StepRecord& r = sim.last_record();
  EXPECT_NEAR(r.gap_m, 32.0, 0.5);
  EXPECT_NEAR(r.gap_m, idm_equilibrium_gap_m(d.idm, 20.0), 0.5);
  EXPECT_NEAR(r.ego_speed_mps, 20.0, 0.05);
  EXPECT_NEAR(r.headway_s, 1.6, 0.03);
  EXPECT_EQ(r.headway_bin, 4);       // 1.5-2 s: the paper's ideal following
  EXPECT_EQ(r.inverse_ttc_bin, 4);   // constant gap
  EXPECT_EQ(r.state_bin, 40);
  EXPECT_EQ(r.collision, 0);
}

// Lead at 25 m/s brakes at b = 1.5 m/s^2 from t = 10 s to a stop (16.7 s later) and stays;
// the driver follows from the IDM equilibrium with its 1 s delay. Returns the least gap.
double least_gap_behind_braking_lead(const SyntheticDriverParams& d, StepRecord* last) {
  const double v0 = 25.0;
  const double stop_s = 10.0 + v0 / d.idm.comfort_decel_mps2;
  CarFollowingSim sim(params_at(v0, idm_equilibrium_gap_m(d.idm, v0)),
                      LeadProfile::schedule({{0.0, v0}, {10.0, v0}, {stop_s, 0.0}}), d);
  double min_gap = 1e9;
  for (int i = 0; i < 120 * 60; ++i) {
    const StepRecord& r = sim.step();
    EXPECT_EQ(r.collision, 0) << "t = " << r.time_s;
    if (r.collision != 0) break;
    min_gap = std::min(min_gap, r.gap_m);
  }
  *last = sim.last_record();
  return min_gap;
}

TEST(CarFollowingSim, NoCollisionBehindALeadBrakingAtB) {
  StepRecord last;
  // Noise off: the delayed driver brakes a little harder than the lead (about 1.7 m/s^2)
  // and stops 1.2 m behind it, inside s0 = 2 m (a 1 s delay costs part of the margin).
  const double quiet = least_gap_behind_braking_lead(quiet_driver(1.0), &last);
  EXPECT_GT(quiet, 1.0);
  EXPECT_NEAR(last.ego_speed_mps, 0.0, 0.05);  // stopped behind the lead
  EXPECT_GT(last.brake_pedal, 0.0);            // and holding on the brake
  EXPECT_LT(last.gap_m, 2.0);
  // The default driver, with perception noise (seed 1): still no contact.
  const double noisy = least_gap_behind_braking_lead(SyntheticDriverParams{}, &last);
  EXPECT_GT(noisy, 0.5);
  EXPECT_NEAR(last.ego_speed_mps, 0.0, 0.05);
}

TEST(CarFollowingSim, DelayedDriverRespondsOneDelayAfterTheLead) {
  // The lead starts braking at t = 10 s. A driver without delay responds within a few
  // steps (the lead's own speed must first change); with 1 s delay, 1 s later.
  auto onset_s = [](double delay_s) {
    SyntheticDriverParams d = quiet_driver(delay_s);
    CarFollowingSim sim(params_at(25.0, idm_equilibrium_gap_m(d.idm, 25.0)),
                        LeadProfile::schedule({{0.0, 25.0}, {10.0, 25.0}, {20.0, 10.0}}), d);
    for (int i = 0; i < 120 * 20; ++i) {
      const StepRecord& r = sim.step();
      if (r.time_s > 5.0 && sim.driver_output().wanted_accel_mps2 < -0.05) return r.time_s;
    }
    return -1.0;
  };
  const double immediate = onset_s(0.0);
  EXPECT_GT(immediate, 10.0);
  EXPECT_LT(immediate, 10.5);
  EXPECT_NEAR(onset_s(1.0) - immediate, 1.0, 2.0 / 120.0);
}

TEST(CarFollowingSim, HapticForcePushesARelaxedFootBack) {
  auto pedal_after = [](int action, FootMode mode) {
    SyntheticDriverParams d = quiet_driver(1.0);
    d.foot.mode = mode;
    d.compensation_time_s = 0.0;  // the admittance alone: the foot never pushes through
    CarFollowingSim sim(params_at(20.0, 40.0), LeadProfile::constant(20.0), d);
    sim.set_haptic_action(action);
    double foot_N = 0.0;
    for (int i = 0; i < 60; ++i) foot_N = sim.step().foot_force_N;  // 0.5 s: before the driver reacts
    // How far the pedal sits behind where the foot wants it, and the foot's extra force.
    const FootCommand& foot = sim.driver_output().foot;
    return std::pair{foot.target_position - sim.pedal_state().position, foot_N - foot.feedforward_N};
  };
  const auto [free_lag, free_N] = pedal_after(0, FootMode::Relax);
  const auto [relaxed_lag, relaxed_N] = pedal_after(1, FootMode::Relax);
  const auto [resist_lag, resist_N] = pedal_after(1, FootMode::Resist);
  EXPECT_NEAR(free_lag, 0.0, 1e-3);
  EXPECT_NEAR(free_N, 0.0, 0.1);
  // The small action (10 N) against 1200 + 333 N/m moves a relaxed foot back
  // 10 / (1533.3 * 0.06) = 0.109 of travel; against 6000 + 333 N/m, 0.026.
  EXPECT_NEAR(relaxed_lag, 0.1087, 0.005);
  EXPECT_NEAR(resist_lag, 0.0263, 0.002);
  // The resisting foot shows the effort instead: 10 * 6000 / 6333 = 9.47 N beyond holding
  // the spring; the relaxed one 10 * 1200 / 1533 = 7.83 N.
  EXPECT_NEAR(resist_N, 9.47, 0.3);
  EXPECT_NEAR(relaxed_N, 7.83, 0.3);
}

// Mean headway and mean windowed effort over the last minute of three minutes behind a
// constant 25 m/s lead, an attentive quiet driver, the haptic action held throughout.
std::pair<double, double> steady_following(int action, double compensation_time_s) {
  SyntheticDriverParams d = quiet_driver(1.0);
  d.compensation_time_s = compensation_time_s;
  CarFollowingSim sim(params_at(25.0, 40.0), LeadProfile::constant(25.0), d);
  sim.set_haptic_action(action);
  double headway_sum = 0.0, effort_sum = 0.0;
  const int steps = 120 * 180, last = 120 * 60;
  for (int i = 0; i < steps; ++i) {
    const StepRecord& r = sim.step();
    if (i >= steps - last) {
      headway_sum += r.headway_s;
      effort_sum += sim.comfort().effort_N;
    }
  }
  return {headway_sum / last, effort_sum / last};
}

TEST(CarFollowingSim, AnAttentiveDriverCompensatesASteadyForceAndPaysInEffort) {
  const auto [free_headway_s, free_effort_N] = steady_following(0, 1.5);
  const auto [pushed_headway_s, pushed_effort_N] = steady_following(2, 1.5);
  // The IDM equilibrium behind 25 m/s (v0 = 33.3 m/s, T = 1.5 s, s0 = 2 m):
  // s = (2 + 37.5) / sqrt(1 - (25/33.3)^4) = 47.6 m, i.e. 1.9 s of headway.
  EXPECT_NEAR(free_headway_s, 1.90, 0.03);
  EXPECT_NEAR(free_effort_N, 0.0, 0.05);
  // With 25 N pushing back, the foot pushes 25 N more: the headway stays within 1 %,
  // and the effort (foot force beyond the spring, which at rest balances the haptic force
  // whatever the foot does) is 25 N.
  EXPECT_NEAR(pushed_headway_s, free_headway_s, 0.01 * free_headway_s);
  EXPECT_NEAR(pushed_effort_N, 25.0, 0.25);
  // Without compensation the same force is a speed limiter: the foot yields 0.27 of travel
  // for good and the driver falls far back (the IDM's free-road term is weak near v0).
  const auto [yielding_headway_s, yielding_effort_N] = steady_following(2, 0.0);
  EXPECT_GT(yielding_headway_s, 1.3 * free_headway_s);
  EXPECT_NEAR(yielding_effort_N, 25.0, 0.25);  // at rest the foot still holds the whole force
}

TEST(CarFollowingSim, ScriptedTraceDrivesThePedal) {
  ScriptedDriverParams s;
  s.pedal_trace = {{0.0, 0.3, 0.0}, {5.0, 0.3, 0.0}, {6.0, 0.0, 0.3}};
  CarFollowingSim sim(params_at(20.0, 40.0), LeadProfile::constant(20.0), s);
  for (int i = 0; i < 240; ++i) sim.step();
  EXPECT_NEAR(sim.pedal_state().position, 0.3, 1e-3);
  for (int i = 0; i < 600; ++i) sim.step();
  EXPECT_NEAR(sim.pedal_state().position, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(sim.last_record().brake_pedal, 0.3);
  EXPECT_LT(sim.last_record().ego_accel_mps2, -2.0);
}

TEST(CarFollowingSim, DistractionIsRecordedAndSeeded) {
  auto run = [](std::uint64_t seed) {
    CarFollowingParams p = params_at(25.0, 40.0);
    p.distraction.enabled = true;
    p.seed = seed;
    CarFollowingSim sim(p, LeadProfile::sinusoid({}), SyntheticDriverParams{});
    std::vector<StepRecord> log;
    for (int i = 0; i < 120 * 30; ++i) log.push_back(sim.step());
    return log;
  };
  const auto a = run(42);
  const auto b = run(42);
  EXPECT_EQ(format_step_csv(a), format_step_csv(b));  // bitwise replay from the seed
  const auto off = std::count_if(a.begin(), a.end(), [](const StepRecord& r) { return r.eyes_on_road == 0; });
  EXPECT_GT(off, 120 * 2);  // some glances away in 30 s
  EXPECT_LT(off, 120 * 20);
  EXPECT_NE(format_step_csv(run(43)), format_step_csv(a));
}

TEST(CarFollowingSim, RewardIsComfortAndActionsAreChecked) {
  CarFollowingSim sim(params_at(20.0, 34.31), LeadProfile::constant(20.0), quiet_driver(1.0));
  for (int i = 0; i < 600; ++i) sim.step();
  EXPECT_EQ(sim.last_record().reward, 1.0);  // steady following with no haptic force
  EXPECT_THROW(sim.set_haptic_action(3), std::out_of_range);
  sim.set_haptic_action(2);
  for (int i = 0; i < 240; ++i) sim.step();
  EXPECT_EQ(sim.last_record().action, 2);
  EXPECT_EQ(sim.last_record().haptic_force_N, 25.0);
  EXPECT_EQ(sim.last_record().reward, 0.0);  // the large force is felt: not comfortable
}


TEST(CarFollowingSim, ARiseInHapticForceOfAtLeastTheOnsetCuesTheDistractedDriver) {
  // Eyes off from t = 1 s for 3 s (fixed glances); the force changes at t = 1.5 s.
  auto glances_cut_after = [](int from_action, int to_action, double onset_N) {
    CarFollowingParams p = params_at(25.0, 40.0);
    p.distraction.enabled = true;
    p.distraction.eyes_on = {1.0, 0.0, 0.5, 15.0};
    p.distraction.eyes_off = {3.0, 0.0, 0.2, 4.0};
    p.distraction.alert.enabled = true;
    p.distraction.alert.onset_N = onset_N;
    CarFollowingSim sim(p, LeadProfile::constant(25.0), quiet_driver(1.0));
    sim.set_haptic_action(from_action);
    for (int i = 0; i < 180; ++i) sim.step();  // 1.5 s
    EXPECT_EQ(sim.last_record().eyes_on_road, 0);
    sim.set_haptic_action(to_action);
    return sim.glances_cut();
  };
  // Forces 0, 10, 25 N: rises of 10, 25 and 15 N are felt at a 5 N onset ...
  EXPECT_EQ(glances_cut_after(0, 1, 5.0), 1u);
  EXPECT_EQ(glances_cut_after(0, 2, 5.0), 1u);
  EXPECT_EQ(glances_cut_after(1, 2, 5.0), 1u);
  // ... a fall, no change, or a rise below the onset are not.
  EXPECT_EQ(glances_cut_after(2, 0, 5.0), 0u);
  EXPECT_EQ(glances_cut_after(1, 1, 5.0), 0u);
  EXPECT_EQ(glances_cut_after(1, 2, 20.0), 0u);
}

}  // namespace
}  // namespace satsim::car
