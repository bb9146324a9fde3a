// Fuzzes checkpoint files: the first byte picks the whole file (header and checksum) or
// a bare payload for the gridworld or the car-following decoder, so mutations reach the
// decoders past the checksum. Anything is either a checkpoint that fits the scenario or
// one InputError.
#include <cstdint>
#include <string>
#include <string_view>

#include "config/scenario.h"
#include "core/input_error.h"
#include "runner/checkpoint/file.h"
#include "runner/following/checkpoint.h"
#include "runner/gridworld/checkpoint.h"

namespace {
const char* kCatalogue = SATSIM_SOURCE_DIR "/tests/catalogue";

const satsim::config::FollowingScenario& following() {
  static const auto s = std::get<satsim::config::FollowingScenario>(
      satsim::config::load_scenario(std::string(kCatalogue) + "/valid_following.toml").spec);
  return s;
}
const satsim::runner::GridCheckpointShape& grid_shape() {
  static const auto shape = satsim::runner::grid_checkpoint_shape(std::get<satsim::config::GridScenario>(
      satsim::config::load_scenario(std::string(kCatalogue) + "/valid.toml").spec));
  return shape;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: (void)satsim::runner::parse_checkpoint(bytes, "state.ckpt"); break;
      case 1: (void)satsim::runner::decode_grid_checkpoint(bytes, "state.ckpt", grid_shape()); break;
      default:
        (void)satsim::runner::decode_following_checkpoint(bytes, "state.ckpt", following(), "/nonexistent");
    }
  } catch (const satsim::InputError&) {
  }
  return 0;
}
