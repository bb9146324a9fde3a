// The log row (sim/car/step_record.h): kStepRecordColumns names each field of StepRecord in
// the order a log's columns hold them, and a default row is a step with the eyes on the road.

#include "sim/car/step_record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "sim/car/step_log.h"

namespace satsim::car {
namespace {

TEST(StepRecord, TheColumnsInTheirOrder) {
  const std::vector<std::string_view> expected = {
      "time_s",         "lead_position_m", "ego_position_m", "lead_speed_mps", "ego_speed_mps",  "lead_accel_mps2",
      "ego_accel_mps2", "gap_m",           "headway_s",      "inverse_ttc_per_s", "headway_bin", "inverse_ttc_bin",
      "state_bin",      "pedal_position",  "brake_pedal",    "foot_force_N",   "haptic_force_N", "action",
      "reward",         "eyes_on_road",    "collision"};
  EXPECT_EQ(std::vector<std::string_view>(kStepRecordColumns.begin(), kStepRecordColumns.end()), expected);
  EXPECT_EQ(std::set<std::string_view>(kStepRecordColumns.begin(), kStepRecordColumns.end()).size(), 21u);
}

// The fields of one row as written.
std::vector<std::string> fields(const StepRecord& r) {
  std::string row;
  append_step_csv_row(r, row);
  std::vector<std::string> out(1);
  for (char c : row) {
    if (c == ',') out.emplace_back();
    else if (c != '\n') out.back() += c;
  }
  return out;
}

// The written field under the column `name`.
std::string column(const StepRecord& r, std::string_view name) {
  const auto at = std::find(kStepRecordColumns.begin(), kStepRecordColumns.end(), name);
  return fields(r).at(static_cast<std::size_t>(at - kStepRecordColumns.begin()));
}

TEST(StepRecord, EachColumnHoldsTheFieldOfItsName) {
  // A distinct value in every field: the step_log.cpp static_assert checks only the count.
  const StepRecord r{.time_s = 1.5, .lead_position_m = 2.5, .ego_position_m = 3.5, .lead_speed_mps = 4.5,
                     .ego_speed_mps = 5.5, .lead_accel_mps2 = 6.5, .ego_accel_mps2 = 7.5, .gap_m = 8.5,
                     .headway_s = 9.5, .inverse_ttc_per_s = 10.5, .headway_bin = 11, .inverse_ttc_bin = 12,
                     .state_bin = 13, .pedal_position = 14.5, .brake_pedal = 15.5, .foot_force_N = 16.5,
                     .haptic_force_N = 17.5, .action = 18, .reward = 19.5, .eyes_on_road = 20, .collision = 21};
  EXPECT_EQ(column(r, "time_s"), "1.5");
  EXPECT_EQ(column(r, "lead_position_m"), "2.5");
  EXPECT_EQ(column(r, "ego_position_m"), "3.5");
  EXPECT_EQ(column(r, "lead_speed_mps"), "4.5");
  EXPECT_EQ(column(r, "ego_speed_mps"), "5.5");
  EXPECT_EQ(column(r, "lead_accel_mps2"), "6.5");
  EXPECT_EQ(column(r, "ego_accel_mps2"), "7.5");
  EXPECT_EQ(column(r, "gap_m"), "8.5");
  EXPECT_EQ(column(r, "headway_s"), "9.5");
  EXPECT_EQ(column(r, "inverse_ttc_per_s"), "10.5");
  EXPECT_EQ(column(r, "headway_bin"), "11");
  EXPECT_EQ(column(r, "inverse_ttc_bin"), "12");
  EXPECT_EQ(column(r, "state_bin"), "13");
  EXPECT_EQ(column(r, "pedal_position"), "14.5");
  EXPECT_EQ(column(r, "brake_pedal"), "15.5");
  EXPECT_EQ(column(r, "foot_force_N"), "16.5");
  EXPECT_EQ(column(r, "haptic_force_N"), "17.5");
  EXPECT_EQ(column(r, "action"), "18");
  EXPECT_EQ(column(r, "reward"), "19.5");
  EXPECT_EQ(column(r, "eyes_on_road"), "20");
  EXPECT_EQ(column(r, "collision"), "21");
  // And read back by name into the same field.
  std::string log = step_csv_header();
  append_step_csv_row(r, log);
  const auto back = parse_step_csv(log, "log.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].gap_m, 8.5);
  EXPECT_EQ(back[0].headway_bin, 11);
  EXPECT_EQ(back[0].eyes_on_road, 20);
  EXPECT_EQ(back[0].collision, 21);
}

TEST(StepRecord, ADefaultRowIsAQuietStepWithTheEyesOnTheRoad) {
  const std::vector<std::string> f = fields(StepRecord{});
  ASSERT_EQ(f.size(), kStepRecordColumns.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_EQ(f[i], kStepRecordColumns[i] == "eyes_on_road" ? "1" : "0") << kStepRecordColumns[i];
}

}  // namespace
}  // namespace satsim::car
