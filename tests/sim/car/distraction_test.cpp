#include "sim/car/distraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace satsim::car {
namespace {

TEST(Distraction, EyesOffGlanceStatistics) {
  const DistractionParams p;
  Rng rng(derive_named_seed(7, "glances"));
  const int n = 20000;
  double sum_s = 0.0;
  int short_count = 0;
  double longest_s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = draw_duration_s(p.eyes_off, rng);
    sum_s += d;
    short_count += d <= 2.0 ? 1 : 0;
    longest_s = std::max(longest_s, d);
  }
  // Lognormal(median 1.1 s, log-sd 0.45): mean 1.217 s, P(<= 2 s) = 0.908; the 4 s cap
  // trims a 0.2 % tail. With 20000 draws the standard errors are 0.004 s and 0.002.
  EXPECT_NEAR(sum_s / n, 1.215, 0.015);
  EXPECT_NEAR(static_cast<double>(short_count) / n, 0.908, 0.008);
  EXPECT_GT(longest_s, 3.0);  // a tail exists ...
  EXPECT_LE(longest_s, 4.0);  // ... up to the cap
}

TEST(Distraction, ShareOfTimeEyesOffAndDeterminism) {
  DistractionParams p;
  p.enabled = true;
  const double dt = 1.0 / 120.0;
  auto run = [&](std::uint64_t seed, int steps, int* off_steps, int* glances) {
    Rng rng(seed);
    Distraction d(p, rng);
    bool was_on = true;
    *off_steps = 0;
    *glances = 0;
    for (int i = 0; i < steps; ++i) {
      const bool on = d.step(dt, rng);
      *off_steps += on ? 0 : 1;
      *glances += (was_on && !on) ? 1 : 0;
      was_on = on;
    }
  };
  int off = 0, glances = 0;
  run(11, 120 * 3600, &off, &glances);  // one hour
  // Expected share 1.215 / (1.215 + 3.6) = 0.25; about 750 glances an hour.
  EXPECT_NEAR(static_cast<double>(off) / (120 * 3600), 0.252, 0.02);
  EXPECT_NEAR(glances, 747, 60);
  int off2 = 0, glances2 = 0;
  run(11, 120 * 3600, &off2, &glances2);
  EXPECT_EQ(off, off2);
  EXPECT_EQ(glances, glances2);
}

TEST(Distraction, DisabledMeansAlwaysOnTheRoad) {
  Rng rng(3);
  Distraction d(DistractionParams{}, rng);
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(d.step(0.01, rng));
}


// Glances of exactly 1 s on, 3 s off (log-sd 0) at dt = 0.25 s, so every time is exact in
// binary: the eyes go off on step 4 (t = 1 s) and, uncued, stay off for 12 steps.
DistractionParams fixed_glances(bool alert) {
  DistractionParams p;
  p.enabled = true;
  p.eyes_on = {1.0, 0.0, 0.5, 15.0};
  p.eyes_off = {3.0, 0.0, 0.2, 4.0};
  p.alert.enabled = alert;
  return p;
}

// Steps 16 times, cueing with `response_s` right after step `cue_after` (0 = never);
// returns the steps (1-based) on which the eyes were off.
std::vector<int> off_steps(Distraction& d, Rng& rng, int cue_after, double response_s) {
  std::vector<int> off;
  for (int i = 1; i <= 16; ++i) {
    if (!d.step(0.25, rng)) off.push_back(i);
    if (i == cue_after) d.cue(response_s);
  }
  return off;
}

TEST(Distraction, HapticCueEndsAnEyesOffGlanceAfterTheResponseTime) {
  Rng rng(1);
  Distraction uncued(fixed_glances(true), rng);
  EXPECT_EQ(off_steps(uncued, rng, 0, 0.5), (std::vector<int>{4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
  // Cued just after step 4 (eyes off, 3 s left): 0.5 s later, i.e. two steps, the eyes are
  // back, for their usual 1 s (steps 6-9); the next glance starts on step 10.
  Distraction cued(fixed_glances(true), rng);
  EXPECT_EQ(off_steps(cued, rng, 4, 0.5), (std::vector<int>{4, 5, 10, 11, 12, 13, 14, 15, 16}));
  EXPECT_EQ(cued.glances_cut(), 1u);
}

TEST(Distraction, HapticCueDoesNothingWithEyesOnOrAlertsOffOrAShorterGlanceLeft) {
  Rng rng(1);
  const std::vector<int> uncued{4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  Distraction eyes_on(fixed_glances(true), rng);
  EXPECT_EQ(off_steps(eyes_on, rng, 2, 0.5), uncued);  // cued while looking: no effect
  Distraction alerts_off(fixed_glances(false), rng);
  EXPECT_EQ(off_steps(alerts_off, rng, 4, 0.5), uncued);
  Distraction late(fixed_glances(true), rng);
  // After step 14 only 0.25 s of the glance is left: a 0.5 s response cannot shorten it.
  EXPECT_EQ(off_steps(late, rng, 14, 0.5), uncued);
  EXPECT_EQ(eyes_on.glances_cut() + alerts_off.glances_cut() + late.glances_cut(), 0u);
}

TEST(Distraction, AlertParametersAreChecked) {
  DistractionParams p;
  p.alert.onset_N = 0.0;
  EXPECT_THROW(check_distraction_params(p), std::invalid_argument);
  p.alert.onset_N = 5.0;
  p.alert.response_s = -0.1;
  EXPECT_THROW(check_distraction_params(p), std::invalid_argument);
}

TEST(Distraction, RepeatedCuesHabituateAndTheHabitWearsOff) {
  // Five cues felt while looking (they cut nothing) raise the level to 5; it decays as
  // exp(-t / 60 s), so when the glance starts 0.75 s later it is 4.94: under the default
  // threshold of 5 a cue still works, under a threshold of 4.9 it is ignored.
  Rng rng(1);
  Distraction d(fixed_glances(true), rng);
  EXPECT_TRUE(d.step(0.25, rng));
  for (int i = 0; i < 5; ++i) d.cue(0.5);
  EXPECT_DOUBLE_EQ(d.habituation(), 5.0);
  for (int i = 2; i <= 4; ++i) d.step(0.25, rng);  // step 4: eyes off
  EXPECT_FALSE(d.eyes_on());
  EXPECT_NEAR(d.habituation(), 5.0 * std::exp(-0.75 / 60.0), 1e-12);
  DistractionParams strict = fixed_glances(true);
  strict.alert.habituation_cues = 4.9;
  Distraction h(strict, rng);
  h.step(0.25, rng);
  for (int i = 0; i < 5; ++i) h.cue(0.5);
  for (int i = 2; i <= 4; ++i) h.step(0.25, rng);
  h.cue(0.5);
  EXPECT_EQ(h.glances_cut(), 0u);
  d.cue(0.5);
  EXPECT_EQ(d.glances_cut(), 1u);
  // Habituation off (0 cues): any number of cues keeps working and no level builds up.
  DistractionParams never = fixed_glances(true);
  never.alert.habituation_cues = 0.0;
  Distraction n(never, rng);
  for (int i = 0; i < 100; ++i) n.cue(0.5);
  EXPECT_EQ(n.habituation(), 0.0);
}

}  // namespace
}  // namespace satsim::car
