#pragma once
// Entry point of scenario loading: reads a file, applies --set overrides, and
// builds the scenario of its `mode`. Every problem is an InputError naming the
// file (or "<command line>" for an override), line, column and key.

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "config/following_scenario.h"
#include "config/gridworld_scenario.h"
#include "config/toml_reader.h"

namespace satsim::config {

// One alternative per `mode`: "gridworld" (Section 4) and "car_following" (Section 5).
using ScenarioSpec = std::variant<GridScenario, FollowingScenario>;

struct LoadedScenario {
  std::string file;
  ScenarioSpec spec;
};

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// The same, from text (tests, fuzzing); `base_dir` resolves relative paths in it.
LoadedScenario load_scenario_text(std::string_view text, const std::string& file_name,
                                  const std::filesystem::path& base_dir,
                                  const std::vector<Override>& overrides = {});

// The effective scenario of a loaded spec, as TOML text.
std::string effective_scenario_toml(const ScenarioSpec& spec);

}  // namespace satsim::config
