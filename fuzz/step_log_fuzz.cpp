// Fuzzes the step-log reader of `satsim render`: any text is either a log whose every cell
// passes check_step_log, or one InputError with a line.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/input_error.h"
#include "sim/car/step_log.h"
#include "sim/car/step_log_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto records = satsim::car::parse_step_csv(text, "fuzz.csv");
    satsim::car::check_step_log(records, "fuzz.csv");
  } catch (const satsim::InputError& e) {
    if (e.where().line <= 0) {
      std::fprintf(stderr, "step-log error without a line: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
