// Fuzzes the map parser: any text is either a map or one InputError with a line; a
// map that parses survives format_map -> parse_map unchanged.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/input_error.h"
#include "sim/gridworld/grid_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  satsim::grid::GridMap map;
  try {
    map = satsim::grid::parse_map(text, "fuzz.txt");
  } catch (const satsim::InputError& e) {
    if (e.where().line <= 0) {
      std::fprintf(stderr, "map error without a line: %s\n", e.what());
      std::abort();
    }
    return 0;
  }
  const std::string formatted = satsim::grid::format_map(map);
  if (!(satsim::grid::parse_map(formatted, "formatted.txt") == map)) {
    std::fprintf(stderr, "format_map does not read back:\n%s\n", formatted.c_str());
    std::abort();
  }
  return 0;
}
