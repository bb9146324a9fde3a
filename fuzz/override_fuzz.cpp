// Fuzzes `--set key=value`: any text is either one override, applied to the catalogue's
// valid gridworld and car-following scenarios, or one InputError. An override that loads
// must survive the effective scenario round trip, as for scenario_fuzz.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"

namespace {
const char* kCatalogue = SATSIM_SOURCE_DIR "/tests/catalogue";

const std::string& base_text(bool following) {
  static const std::string grid = satsim::read_file(std::string(kCatalogue) + "/valid.toml");
  static const std::string car = satsim::read_file(std::string(kCatalogue) + "/valid_following.toml");
  return following ? car : grid;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool following = (data[0] & 1) != 0;  // the first byte picks the base scenario
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  satsim::config::LoadedScenario loaded;
  try {
    const satsim::config::Override o = satsim::config::parse_override(text);
    loaded = satsim::config::load_scenario_text(base_text(following), "valid.toml", kCatalogue, {o});
  } catch (const satsim::InputError&) {
    return 0;
  }
  const std::string effective = satsim::config::effective_scenario_toml(loaded.spec);
  try {
    (void)satsim::config::load_scenario_text(effective, "effective.toml", kCatalogue);
  } catch (const satsim::InputError& e) {
    std::fprintf(stderr, "effective scenario does not load again: %s\n%s\n", e.what(), effective.c_str());
    std::abort();
  }
  return 0;
}
