// config/scenario.h: loading by mode, and the effective scenario (what `scenario.toml` of
// every run holds, and what a checkpoint and a sweep's `done` hash) standing alone.
#include "config/scenario.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

namespace fs = std::filesystem;

// Every scenario the repository ships or runs in CI: a .toml with a `mode` (sweep files
// have none) under scenarios/ and tests/regression/.
std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> out;
  for (const char* dir : {"scenarios", "tests/regression"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SATSIM_SOURCE_DIR) / dir)) {
      if (e.path().extension() != ".toml") continue;
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line);)
        if (line.rfind("mode = ", 0) == 0) {
          out.push_back(e.path());
          break;
        }
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Scenario, EveryShippedEffectiveScenarioStandsAloneAndReproducesItself) {
  const auto files = shipped_scenarios();
  ASSERT_GE(files.size(), 15u);  // 19 when written: a broken walk would pass on none
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const LoadedScenario a = load_scenario(file);
    const std::string text = effective_scenario_toml(a.spec);
    // Loaded from a folder where no relative path resolves: maps, traces and scripts are
    // inline, policy files absolute.
    const LoadedScenario b = load_scenario_text(text, "effective.toml", "/nonexistent");
    EXPECT_EQ(a.spec.index(), b.spec.index());
    EXPECT_EQ(effective_scenario_toml(b.spec), text);
  }
}

TEST(Scenario, TheModeChoosesTheReader) {
  const auto error_of = [](const std::string& text) {
    return test::input_error_of([&] { (void)load_scenario_text(text, "m.toml", "."); });
  };
  EXPECT_EQ(error_of("[world]\nmap_text = \"SG\"\n"), "m.toml:1:1: mode: is required (\"gridworld\" or \"car_following\")");
  EXPECT_EQ(error_of("mode = 3\n"), "m.toml:1:8: mode: must be a string, got an integer");
  // Each mode's reader refuses the other's tables: a gridworld file read as car-following.
  EXPECT_EQ(error_of("mode = \"car_following\"\n[world]\nmap_text = \"SG\"\n"), "m.toml:2:1: world: unknown key");
  EXPECT_TRUE(std::holds_alternative<GridScenario>(load_scenario_text("mode = \"gridworld\"\n[world]\nmap_text = \"SG\"\n",
                                                                      "m.toml", ".").spec));
  EXPECT_TRUE(std::holds_alternative<FollowingScenario>(load_scenario_text("mode = \"car_following\"\n", "m.toml", ".").spec));
}

}  // namespace
}  // namespace satsim::config
