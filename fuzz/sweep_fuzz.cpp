// Fuzzes sweep files: any text is either a sweep or one InputError located in the file.
// Sweeps of at most 64 runs are also expanded (their base scenario read, their ids and
// seeds derived), so the expansion sees fuzzed axes and [set] values too.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/input_error.h"
#include "runner/sweep/file.h"
#include "runner/sweep/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const satsim::runner::SweepSpec spec =
        satsim::runner::read_sweep_text(text, "fuzz.toml", SATSIM_SOURCE_DIR "/scenarios/sweeps");
    double runs = spec.seeds;
    for (const auto& a : spec.axes) runs *= static_cast<double>(a.values.size());
    if (runs <= 64) (void)satsim::runner::expand_sweep(spec);
  } catch (const satsim::InputError&) {
  }
  return 0;
}
