#include "sim/car/step_log.h"

#include <gtest/gtest.h>


#include "core/input_error.h"
#include "tests/support/input_error_of.h"

namespace satsim::car {
namespace {

std::vector<StepRecord> sample_records() {
  std::vector<StepRecord> rs;
  for (int i = 0; i < 5; ++i) {
    StepRecord r;
    r.time_s = (i + 1) / 120.0;            // not representable in 9 digits
    r.lead_position_m = 40.0 + 0.25 * i;   // exactly representable
    r.ego_position_m = 1.0 / 3.0 + i;
    r.lead_speed_mps = 25.0;
    r.ego_speed_mps = 24.5 - 0.125 * i;
    r.lead_accel_mps2 = -1.5;
    r.ego_accel_mps2 = 1e-12 * i;
    r.gap_m = 35.5;
    r.headway_s = 1.448979591836735;
    r.inverse_ttc_per_s = -0.014084507042253521;
    r.headway_bin = 3;
    r.inverse_ttc_bin = 4;
    r.state_bin = 31;
    r.pedal_position = 0.2;
    r.brake_pedal = 0.0;
    r.foot_force_N = 24.000123456789;
    r.haptic_force_N = 10.0;
    r.action = i % 3;
    r.reward = 1.0;
    r.eyes_on_road = i % 2;
    r.collision = 0;
    rs.push_back(r);
  }
  return rs;
}

TEST(StepLog, HeaderIsTheColumnList) {
  const std::string h = step_csv_header();
  EXPECT_EQ(h.rfind("time_s,lead_position_m,ego_position_m,", 0), 0u);
  EXPECT_EQ(h.back(), '\n');
  EXPECT_NE(h.find(",eyes_on_road,collision\n"), std::string::npos);
}

TEST(StepLog, RowFormattingIsNineSignificantDigits) {
  StepRecord r;
  r.time_s = 1.0 / 120.0;
  r.gap_m = 35.5;
  r.action = 2;
  std::string row;
  append_step_csv_row(r, row);
  EXPECT_EQ(row.rfind("0.00833333333,0,0,", 0), 0u);
  EXPECT_NE(row.find(",35.5,"), std::string::npos);
  EXPECT_NE(row.find(",2,0,1,0\n"), std::string::npos);  // action, reward, eyes_on_road, collision
}

TEST(StepLog, RoundTripIsExact) {
  const auto records = sample_records();
  const std::string text = format_step_csv(records);
  const auto back = parse_step_csv(text, "mem.csv");
  ASSERT_EQ(back.size(), records.size());
  EXPECT_EQ(format_step_csv(back), text);  // bytes reproduce exactly
  for (std::size_t i = 0; i < records.size(); ++i) {
    // Values with <= 9 significant digits come back bit for bit ...
    EXPECT_EQ(back[i].lead_position_m, records[i].lead_position_m);
    EXPECT_EQ(back[i].ego_speed_mps, records[i].ego_speed_mps);
    EXPECT_EQ(back[i].gap_m, records[i].gap_m);
    EXPECT_EQ(back[i].action, records[i].action);
    EXPECT_EQ(back[i].eyes_on_road, records[i].eyes_on_road);
    // ... the rest to 9 significant digits.
    EXPECT_NEAR(back[i].time_s, records[i].time_s, 5e-9 * records[i].time_s);
    EXPECT_NEAR(back[i].foot_force_N, records[i].foot_force_N, 1e-7);
  }
}

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { parse_step_csv(text, "log.csv"); });
}

TEST(StepLog, BadLogsReportTheLine) {
  const std::string header = step_csv_header();
  std::string good_row;
  append_step_csv_row(StepRecord{}, good_row);
  EXPECT_EQ(error_of("time_s,gap_m\n").rfind("log.csv:1:1: header:", 0), 0u);
  EXPECT_EQ(error_of("").rfind("log.csv:1:1: header:", 0), 0u);
  // Row 3 (line 3) has "x" in the first column.
  std::string bad = good_row;
  bad[0] = 'x';
  EXPECT_EQ(error_of(header + good_row + bad).rfind("log.csv:3:1: time_s: not a number", 0), 0u);
  // A fractional value in an integer column: the 11th column (headway_bin) of line 2.
  std::string frac = good_row;
  std::size_t col = 0;
  for (int commas = 0; commas < 10; ++col) commas += frac[col] == ',' ? 1 : 0;
  frac.replace(col, 1, "1.5");
  EXPECT_NE(error_of(header + frac).find("log.csv:2:" + std::to_string(col + 1) + ": headway_bin: not a number"),
            std::string::npos);
  // Too few and too many fields.
  EXPECT_NE(error_of(header + "0,1,2\n").find("log.csv:2:"), std::string::npos);
  EXPECT_NE(error_of(header + "0,1,2\n").find("missing field"), std::string::npos);
  std::string extra = good_row;
  extra.insert(extra.size() - 1, ",7");
  EXPECT_NE(error_of(header + extra).find("extra fields"), std::string::npos);
}

}  // namespace
}  // namespace satsim::car
