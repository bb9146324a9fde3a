#include "sim/car/sensors.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace satsim::car {
namespace {

TEST(Sensors, HandComputedHeadwayInverseTtcAndBins) {
  const SensorParams p;
  // 30 m at 20 m/s behind a lead at 18 m/s: headway 1.5 s (on the edge: bin 4),
  // inverse TTC 2/30 = 0.0667 /s (between 0.02 and 0.07: bin 5), state 4 * 9 + 5 = 41.
  const SensorReading r = sense(p, 30.0, 20.0, 18.0);
  EXPECT_DOUBLE_EQ(r.headway_s, 1.5);
  EXPECT_DOUBLE_EQ(r.inverse_ttc_per_s, 2.0 / 30.0);
  EXPECT_EQ(r.headway_bin, 4);
  EXPECT_EQ(r.inverse_ttc_bin, 5);
  EXPECT_EQ(r.state_bin, 41);
}

TEST(Sensors, OpeningGapAndFarLead) {
  const SensorParams p;
  // 60 m at 10 m/s, lead at 16 m/s: headway 6 s (>= 4.5: bin 8), inverse TTC -0.1 (bin 2).
  const SensorReading r = sense(p, 60.0, 10.0, 16.0);
  EXPECT_DOUBLE_EQ(r.headway_s, 6.0);
  EXPECT_DOUBLE_EQ(r.inverse_ttc_per_s, -0.1);
  EXPECT_EQ(r.headway_bin, 8);
  EXPECT_EQ(r.inverse_ttc_bin, 2);
  EXPECT_EQ(r.state_bin, 8 * 9 + 2);
}

TEST(Sensors, EdgesBelongToTheUpperBin) {
  const SensorParams p;
  EXPECT_EQ(bin_of(p.headway_edges_s, 0.4999), 0);
  EXPECT_EQ(bin_of(p.headway_edges_s, 0.5), 1);
  EXPECT_EQ(bin_of(p.headway_edges_s, 1.9999), 4);
  EXPECT_EQ(bin_of(p.headway_edges_s, 2.0), 5);
  EXPECT_EQ(bin_of(p.headway_edges_s, 4.5), 8);
  EXPECT_EQ(bin_of(p.inverse_ttc_edges_per_s, 0.0), 4);
  EXPECT_EQ(bin_of(p.inverse_ttc_edges_per_s, -0.02), 4);
  EXPECT_EQ(bin_of(p.inverse_ttc_edges_per_s, 0.02), 5);
  EXPECT_EQ(bin_of(p.inverse_ttc_edges_per_s, -1.0), 0);
}

TEST(Sensors, ZeroSpeedAndZeroGapGuards) {
  const SensorParams p;
  // Stopped ego: the headway is the 10 s cap, not a division by zero.
  EXPECT_DOUBLE_EQ(time_headway_s(p, 5.0, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(time_headway_s(p, 5.0, 0.05), 10.0);   // below min_speed_mps = 0.1
  EXPECT_DOUBLE_EQ(time_headway_s(p, 500.0, 20.0), 10.0); // 25 s capped
  // Touching or overlapping: headway 0; inverse TTC uses the 0.1 m floor and is clipped at 10.
  EXPECT_DOUBLE_EQ(time_headway_s(p, 0.0, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(time_headway_s(p, -0.3, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(inverse_ttc_per_s(p, 0.0, 0.5, 0.0), 5.0);   // 0.5 / 0.1
  EXPECT_DOUBLE_EQ(inverse_ttc_per_s(p, 0.0, 20.0, 0.0), 10.0); // 200 clipped
  EXPECT_DOUBLE_EQ(inverse_ttc_per_s(p, 0.0, 0.0, 20.0), -10.0);
  EXPECT_DOUBLE_EQ(inverse_ttc_per_s(p, 10.0, 0.0, 0.0), 0.0);
  const SensorReading stopped = sense(p, 5.0, 0.0, 0.0);
  EXPECT_EQ(stopped.state_bin, 8 * 9 + 4);
  const SensorReading contact = sense(p, 0.0, 3.0, 0.0);
  EXPECT_EQ(contact.state_bin, 0 * 9 + 8);
}

TEST(Sensors, ParamsAreChecked) {
  SensorParams p;
  p.headway_edges_s[3] = p.headway_edges_s[2];
  EXPECT_THROW(check_sensor_params(p), std::invalid_argument);
  p = SensorParams{};
  p.headway_cap_s = 0.0;
  EXPECT_THROW(check_sensor_params(p), std::invalid_argument);
  EXPECT_NO_THROW(check_sensor_params(SensorParams{}));
}

}  // namespace
}  // namespace satsim::car
