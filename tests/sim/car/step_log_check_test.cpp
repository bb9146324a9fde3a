// check_step_log: the first value no simulation could log is refused at its row and column.
#include "sim/car/step_log_check.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "tests/support/input_error_of.h"

namespace satsim::car {
namespace {

// Two plausible rows 0.1 s apart (state 4 x 9 + 4 = 40).
std::vector<StepRecord> two_rows() {
  StepRecord r;
  r.headway_bin = 4;
  r.inverse_ttc_bin = 4;
  r.state_bin = 40;
  r.pedal_position = 0.3;
  r.headway_s = 2;
  std::vector<StepRecord> rows{r, r};
  rows[1].time_s = 0.1;
  return rows;
}

std::string error_of(const std::vector<StepRecord>& rows) {
  return test::input_error_of([&] { check_step_log(rows, "log.csv"); });
}

TEST(StepLogCheck, AcceptsAPlausibleLog) { EXPECT_EQ(error_of(two_rows()), test::kNoError); }

TEST(StepLogCheck, RefusesTheFirstImpossibleValueAtItsLineAndColumn) {
  auto rows = two_rows();
  rows[1].gap_m = std::nan("");
  EXPECT_EQ(error_of(rows), "log.csv:3: gap_m: must be a finite number, got nan");
  rows = two_rows();
  rows[1].time_s = 0;  // the line of the second row is 3: the header is line 1
  EXPECT_EQ(error_of(rows), "log.csv:3: time_s: must be later than the row before (0), got 0");
  rows = two_rows();
  rows[0].state_bin = 41;
  EXPECT_EQ(error_of(rows), "log.csv:2: state_bin: must be headway_bin x 9 + inverse_ttc_bin (40), got 41");
  rows = two_rows();
  rows[1].eyes_on_road = 2;
  EXPECT_EQ(error_of(rows), "log.csv:3: eyes_on_road: must be in [0, 1], got 2");
  rows = two_rows();
  rows[1].time_s = 1e6 + 1;
  EXPECT_EQ(error_of(rows), "log.csv:3: time_s: must be in [0, 1e6] s, got 1000001");
  rows = two_rows();
  rows[0].ego_position_m = 2e9;
  EXPECT_EQ(error_of(rows), "log.csv:2: ego_position_m: must be within +-1e9, got 2e+09");
  rows = two_rows();
  rows[0].brake_pedal = -0.5;
  EXPECT_EQ(error_of(rows), "log.csv:2: brake_pedal: must be in [0, 1], got -0.5");
}

}  // namespace
}  // namespace satsim::car
