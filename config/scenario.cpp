#include "config/scenario.h"

#include <sstream>

#include "core/atomic_file.h"

namespace satsim::config {

LoadedScenario load_scenario_text(std::string_view text, const std::string& file_name,
                                  const std::filesystem::path& base_dir, const std::vector<Override>& overrides) {
  const Document doc = parse_document(text, file_name, overrides);
  Section root = root_section(doc);
  if (!root.has("mode")) root.fail_here("mode: is required (\"gridworld\")");
  const std::string mode = root.choice("mode", "", {"gridworld"});
  LoadedScenario out{file_name, read_grid_scenario(doc, base_dir)};
  (void)mode;
  return out;
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  const std::string text = read_file(file);
  return load_scenario_text(text, file.string(), file.parent_path(), overrides);
}

std::string effective_scenario_toml(const ScenarioSpec& spec) {
  std::ostringstream ss;
  std::visit([&](const auto& s) { ss << grid_scenario_to_toml(s) << "\n"; }, spec);
  return ss.str();
}

}  // namespace satsim::config
