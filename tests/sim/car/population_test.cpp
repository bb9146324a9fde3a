#include "sim/car/population.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace satsim::car {
namespace {

bool within(double x, const UniformRange& r) { return x >= r.lo && x < r.hi; }

TEST(Population, DrawsAreWithinRanges) {
  const PopulationParams p;
  const auto drivers = draw_population(p, 2024);
  ASSERT_EQ(drivers.size(), 13u);
  int modes[3] = {0, 0, 0};
  for (const DriverProfile& d : drivers) {
    EXPECT_TRUE(within(d.driver.idm.max_accel_mps2, p.max_accel_mps2));
    EXPECT_TRUE(within(d.driver.idm.comfort_decel_mps2, p.comfort_decel_mps2));
    EXPECT_TRUE(within(d.driver.idm.min_gap_m, p.min_gap_m));
    EXPECT_TRUE(within(d.driver.idm.time_headway_s, p.time_headway_s));
    EXPECT_TRUE(within(d.driver.idm.desired_speed_mps, p.desired_speed_mps));
    EXPECT_TRUE(within(d.driver.reaction_delay_s, p.reaction_delay_s));
    EXPECT_TRUE(within(d.driver.gap_noise_rel_sd, p.gap_noise_rel_sd));
    EXPECT_TRUE(within(d.driver.closing_speed_noise_sd_mps, p.closing_speed_noise_sd_mps));
    EXPECT_TRUE(within(d.driver.foot_transfer_s, p.foot_transfer_s));
    EXPECT_TRUE(within(d.distraction.eyes_off.median_s, p.eyes_off_median_s));
    EXPECT_EQ(d.driver.idm.delta, 4.0);  // not drawn: from the base
    ++modes[static_cast<int>(d.driver.foot.mode)];
    EXPECT_NO_THROW(check_synthetic_driver_params(d.driver));
  }
  EXPECT_EQ(modes[0] + modes[1] + modes[2], 13);
}

TEST(Population, DeterministicAndStableUnderCount) {
  const PopulationParams p;
  const auto a = draw_population(p, 99);
  const auto b = draw_population(p, 99);
  EXPECT_EQ(population_csv(a), population_csv(b));
  PopulationParams five = p;
  five.count = 5;
  const auto c = draw_population(five, 99);
  ASSERT_EQ(c.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(c[i].seed, a[i].seed);
    EXPECT_EQ(c[i].driver.idm.time_headway_s, a[i].driver.idm.time_headway_s);
  }
  EXPECT_NE(population_csv(draw_population(p, 100)), population_csv(a));
}

TEST(Population, CsvRecordsEveryDriver) {
  const auto drivers = draw_population(PopulationParams{}, 5);
  const std::string csv = population_csv(drivers);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 14);
  EXPECT_EQ(csv.rfind("index,seed,max_accel_mps2,", 0), 0u);
}

TEST(Population, FixedRangeGivesTheValue) {
  PopulationParams p;
  p.time_headway_s = {1.7, 1.7};
  for (const auto& d : draw_population(p, 1)) EXPECT_EQ(d.driver.idm.time_headway_s, 1.7);
  p.min_gap_m = {3.0, 2.0};
  EXPECT_THROW(draw_population(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::car
