#pragma once
// The short car-following run the tests of runner/following/ share: 120 s of training on
// population member 0 of seed 5, then three subjects of two 30 s test segments (a second
// or two of CPU). A test that needs another variant gives overrides, so what differs is
// written where it differs.

#include <filesystem>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "config/scenario.h"

namespace satsim::test {

inline const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

inline constexpr const char* kShortScenario = R"(mode = "car_following"
name = "short"
seed = 5
[simulation]
train_duration_s = 120
test_duration_s = 30
[reward]
reversal_low_per_s = 2
[phases.test]
subjects = 3
)";

inline config::FollowingScenario short_scenario(const std::vector<config::Override>& overrides = {}) {
  return std::get<config::FollowingScenario>(
      config::load_scenario_text(kShortScenario, "short.toml", kScenarios, overrides).spec);
}

// The base of a test suite whose tests share one scenario, made by Make() once, on first use.
template <auto Make>
class ScenarioSuite : public ::testing::Test {
 protected:
  static const config::FollowingScenario& scenario() {
    static const config::FollowingScenario s = Make();
    return s;
  }
};

}  // namespace satsim::test
