// Fuzzes the scenario loader: any text is either a scenario or one InputError. A
// scenario that loads must also load again from its own effective-scenario TOML
// (what `satsim run` writes as scenario.toml and promises to repeat).
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "config/scenario.h"
#include "core/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Relative map paths resolve as for scenarios/gridworld/*.toml, so the seeds find their maps.
  const char* base_dir = SATSIM_SOURCE_DIR "/scenarios/gridworld";
  satsim::config::LoadedScenario loaded;
  try {
    loaded = satsim::config::load_scenario_text(text, "fuzz.toml", base_dir);
  } catch (const satsim::InputError&) {
    return 0;
  }
  const std::string effective = satsim::config::effective_scenario_toml(loaded.spec);
  try {
    (void)satsim::config::load_scenario_text(effective, "effective.toml", base_dir);
  } catch (const satsim::InputError& e) {
    std::fprintf(stderr, "effective scenario does not load again: %s\n%s\n", e.what(), effective.c_str());
    std::abort();
  }
  return 0;
}
