// sim/car/vehicle_params.h: the default car is valid, and validate names the field with the
// caller's prefix, its powertrain's under prefix + "powertrain.", including the rules that
// tie one field to another (wheelbase inside the body, suspension travel within the spring).
#include "sim/car/vehicle_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/invalid_argument_of.h"

namespace satsim::car {
namespace {

std::string invalid_message(const VehicleParams& v, const std::string& prefix) {
  return test::invalid_argument_of([&] { validate(v, prefix); });
}

TEST(VehicleParams, TheDefaultCarIsValid) {
  EXPECT_NO_THROW(validate(VehicleParams{}));
  EXPECT_NO_THROW(validate(VehicleParams{}, "lead."));
}

TEST(VehicleParams, ErrorsNameTheFieldWithTheCallersPrefix) {
  VehicleParams v;
  v.mass_kg = -1.0;
  EXPECT_EQ(invalid_message(v, "ego."), "ego.mass_kg: must be in [100, 40000]");
  v.mass_kg = 40000.0;  // the end of the range is in it
  EXPECT_EQ(invalid_message(v, "ego."), "(no exception)");
  v.mass_kg = std::nan("");
  EXPECT_EQ(invalid_message(v, "vehicle."), "vehicle.mass_kg: must be in [100, 40000]");
  v = VehicleParams{};
  v.powertrain.max_brake_decel_mps2 = 0.0;
  EXPECT_EQ(invalid_message(v, "lead."), "lead.powertrain.max_brake_decel_mps2: must be in (0, 12]");
}

TEST(VehicleParams, RulesThatTieOneFieldToAnother) {
  VehicleParams v;
  v.length_m = 2.8;  // the default wheelbase: it must fit inside the body
  EXPECT_EQ(invalid_message(v, "ego."), "ego.wheelbase_m: must be in (0, length_m)");
  v = VehicleParams{};
  v.max_suspension_travel_m = 0.31;  // the spring's rest length is 0.3 m
  EXPECT_EQ(invalid_message(v, "ego."), "ego.max_suspension_travel_m: must be in (0, suspension_rest_m]");
  v = VehicleParams{};
  // The static sag g / (4 k) must stay under 0.8 of the 0.3 m rest length: k = 10 gives
  // 9.81 / 40 = 0.245 m, above 0.24.
  v.suspension_stiffness = 10.0;
  EXPECT_EQ(invalid_message(v, "ego."),
            "ego.suspension_stiffness: must be high enough that the static sag g/(4k) < 0.8 * suspension_rest_m");
  v.suspension_stiffness = 10.3;  // 9.81 / 41.2 = 0.238 m
  EXPECT_EQ(invalid_message(v, "ego."), "(no exception)");
}

}  // namespace
}  // namespace satsim::car
