// Fuzzes table files (learner/table_io.h, the policies a car-following test reads): any
// text is either tables or one InputError; tables that parse survive format -> parse.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/input_error.h"
#include "learner/table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  satsim::learner::TableFile file;
  try {
    file = satsim::learner::parse_tables(text, "fuzz.tables");
  } catch (const satsim::InputError&) {
    return 0;
  }
  const std::string formatted = satsim::learner::format_tables(file.header, file.tables);
  if (!(satsim::learner::parse_tables(formatted, "formatted.tables").tables == file.tables)) {
    std::fprintf(stderr, "format_tables does not read back:\n%s\n", formatted.c_str());
    std::abort();
  }
  return 0;
}
