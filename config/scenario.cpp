#include "config/scenario.h"

#include <sstream>

#include "core/atomic_file.h"

namespace satsim::config {

LoadedScenario load_scenario_text(std::string_view text, const std::string& file_name,
                                  const std::filesystem::path& base_dir, const std::vector<Override>& overrides) {
  const Document doc = parse_document(text, file_name, overrides);
  Section root = root_section(doc);
  if (!root.has("mode")) root.fail_here("mode: is required (\"gridworld\" or \"car_following\")");
  const std::string mode = root.choice("mode", "", {"gridworld", "car_following"});
  if (mode == "car_following") return LoadedScenario{file_name, read_following_scenario(doc, base_dir)};
  return LoadedScenario{file_name, read_grid_scenario(doc, base_dir)};
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  const std::string text = read_file(file);
  return load_scenario_text(text, file.string(), file.parent_path(), overrides);
}

std::string effective_scenario_toml(const ScenarioSpec& spec) {
  std::ostringstream ss;
  if (const auto* grid = std::get_if<GridScenario>(&spec))
    ss << grid_scenario_to_toml(*grid) << "\n";
  else
    ss << following_scenario_to_toml(std::get<FollowingScenario>(spec)) << "\n";
  return ss.str();
}

}  // namespace satsim::config
