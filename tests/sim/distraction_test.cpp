#include "sim/car/distraction.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace satsim::car
