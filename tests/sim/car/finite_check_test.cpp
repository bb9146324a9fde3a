#include "sim/car/finite_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace satsim::car {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Poison {
  double StepRecord::*record_field;
  double ComfortMeasures::*comfort_field;
  std::string name, column;
};

// Every checked quantity, in the order the check names them (the stages of a step).
const std::vector<Poison> kChecked = {
    {&StepRecord::pedal_position, nullptr, "pedal position", "pedal_position"},
    {&StepRecord::brake_pedal, nullptr, "brake pedal", "brake_pedal"},
    {&StepRecord::foot_force_N, nullptr, "foot force", "foot_force_N"},
    {&StepRecord::haptic_force_N, nullptr, "haptic force", "haptic_force_N"},
    {&StepRecord::lead_position_m, nullptr, "lead position", "lead_position_m"},
    {&StepRecord::lead_speed_mps, nullptr, "lead speed", "lead_speed_mps"},
    {&StepRecord::lead_accel_mps2, nullptr, "lead acceleration", "lead_accel_mps2"},
    {&StepRecord::ego_position_m, nullptr, "ego position", "ego_position_m"},
    {&StepRecord::ego_speed_mps, nullptr, "ego speed", "ego_speed_mps"},
    {&StepRecord::ego_accel_mps2, nullptr, "ego acceleration", "ego_accel_mps2"},
    {&StepRecord::gap_m, nullptr, "gap", "gap_m"},
    {&StepRecord::headway_s, nullptr, "headway", "headway_s"},
    {&StepRecord::inverse_ttc_per_s, nullptr, "inverse TTC", "inverse_ttc_per_s"},
    {nullptr, &ComfortMeasures::effort_N, "comfort effort", "effort_N"},
    {nullptr, &ComfortMeasures::reversal_rate_per_s, "comfort reversal rate", "reversal_rate_per_s"},
    {nullptr, &ComfortMeasures::impedance_N, "comfort impedance", "impedance_N"},
};

StepRecord plausible_record() {
  return {.time_s = 12.5, .lead_position_m = 400.0, .ego_position_m = 360.0, .lead_speed_mps = 25.0,
          .ego_speed_mps = 24.0, .gap_m = 35.5, .headway_s = 1.48, .inverse_ttc_per_s = 0.028,
          .pedal_position = 0.31, .foot_force_N = 26.0};
}

TEST(FiniteCheck, FiniteStepPasses) {
  EXPECT_FALSE(first_non_finite(plausible_record(), ComfortMeasures{}).has_value());
  StepRecord huge = plausible_record();
  huge.ego_position_m = 1.7e308;  // large is not the guard's business
  EXPECT_FALSE(first_non_finite(huge, ComfortMeasures{}).has_value());
}

TEST(FiniteCheck, EachQuantityIsNamedWithItsColumnAndValue) {
  for (const double bad : {kNan, kInf, -kInf}) {
    for (const Poison& p : kChecked) {
      StepRecord r = plausible_record();
      ComfortMeasures c;
      if (p.record_field != nullptr) r.*p.record_field = bad;
      if (p.comfort_field != nullptr) c.*p.comfort_field = bad;
      const auto found = first_non_finite(r, c);
      ASSERT_TRUE(found.has_value()) << p.column;
      EXPECT_EQ(found->name, p.name);
      EXPECT_EQ(found->column, p.column);
      EXPECT_EQ(std::isnan(found->value), std::isnan(bad)) << p.column;
      if (!std::isnan(bad)) {
        EXPECT_EQ(found->value, bad) << p.column;
      }
    }
  }
}

TEST(FiniteCheck, TheEarliestStageIsNamedFirst) {
  // A NaN throttle spreads to the ego car within the same step: the pedal is the cause.
  StepRecord r = plausible_record();
  r.ego_speed_mps = kNan;
  r.gap_m = kNan;
  r.pedal_position = kNan;
  EXPECT_EQ(first_non_finite(r, ComfortMeasures{})->column, "pedal_position");
  r.pedal_position = 0.3;
  EXPECT_EQ(first_non_finite(r, ComfortMeasures{})->column, "ego_speed_mps");
}

}  // namespace
}  // namespace satsim::car
