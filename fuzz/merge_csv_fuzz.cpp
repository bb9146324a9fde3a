// Fuzzes the CSV reading of `satsim merge` (a run's sweep_worlds.csv): any text is either
// rows whose every cell reads as merge reads it, or one InputError with a line.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/input_error.h"
#include "runner/sweep/gridworld_results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = "sweep_worlds.csv";
  try {
    for (const auto& row : satsim::runner::parse_csv_rows(text, file, 7)) {
      (void)satsim::runner::csv_algorithm(row, 0, file);
      (void)satsim::runner::csv_cell<int>(row, 1, file, "world");
      (void)satsim::runner::csv_cell<int>(row, 2, file, "obstacles");
      (void)satsim::runner::csv_cell<int>(row, 3, file, "shortest_path");
      (void)satsim::runner::csv_cell<double>(row, 4, file, "steady_path_length");
      (void)satsim::runner::csv_cell<double>(row, 5, file, "steady_collisions");
      (void)satsim::runner::csv_cell<int>(row, 6, file, "convergence_epoch");
    }
  } catch (const satsim::InputError& e) {
    if (e.where().line <= 0) {
      std::fprintf(stderr, "CSV error without a line: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
