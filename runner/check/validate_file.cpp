#include "runner/check/validate_file.h"

#include "config/scenario.h"
#include "core/input_error.h"
#include "runner/mode_dispatch.h"
#include "runner/sweep/file.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {
namespace {

// nullopt: not a sweep file (it has no `base`), so the scenario's own error stands.
std::optional<std::size_t> validate_as_sweep(const std::string& file) {
  SweepSpec spec;
  try {
    spec = read_sweep_file(file);
  } catch (const InputError& e) {
    if (std::string(e.what()).find("base: is required") != std::string::npos) return std::nullopt;
    throw;
  }
  const SweepPlan plan = expand_sweep(spec);
  (void)load_sweep_run_scenarios(spec, plan);
  return plan.runs.size();
}

}  // namespace

std::optional<std::size_t> validate_file(const std::string& file, const std::vector<config::Override>& overrides) {
  config::LoadedScenario loaded;
  try {
    loaded = config::load_scenario(file, overrides);
  } catch (const InputError& e) {
    if (std::string(e.what()).find("mode: is required") == std::string::npos || !overrides.empty()) throw;
    const std::optional<std::size_t> runs = validate_as_sweep(file);
    if (!runs) throw;
    return runs;
  }
  build_run_inputs(loaded.spec);  // random worlds must be drawable too
  return std::nullopt;
}

}  // namespace satsim::runner
