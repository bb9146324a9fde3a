// Fuzzes the pedal-trace and lead-trace readers (the first byte picks one): any text is
// either a trace or one InputError.
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "sim/car/driver_scripted.h"
#include "sim/car/lead_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if ((data[0] & 1) != 0)
      (void)satsim::car::parse_pedal_trace_csv(text, "pedal.csv");
    else
      (void)satsim::car::LeadProfile::parse_trace(text, "lead.csv");
  } catch (const satsim::InputError&) {
  }
  return 0;
}
