#include "runner/sweep/runs.h"

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/rng.h"

namespace satsim::runner {

std::string run_marker(const SweepRun& run, const config::ScenarioSpec& scenario) {
  const std::string effective = config::effective_scenario_toml(scenario);
  return "run = \"" + run.id + "\"\nscenario = \"" + hex64(fnv1a64(effective)) + "\"\n";
}

bool run_finished(const std::filesystem::path& run_dir, const std::string& marker) {
  const auto path = run_dir / "done";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return read_file(path) == marker;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace satsim::runner
