#pragma once
// Reading a sweep's results back from its output folders (docs/SWEEPS.md, "Output
// folder"), in either mode: the plan, where each finished run is, and the rows of the
// CSV files the runs wrote (a gridworld run's results: runner/sweep/gridworld_results.h). `satsim merge` and `satsim bench paper` build their tables
// from these, so a table made from shards equals one made in a single process.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "runner/sweep/plan.h"

namespace satsim::runner {

// The plan of folders that hold one sweep (DIR/sweep_plan.toml, the same bytes in each).
// Throws InputError when a plan is missing or the folders hold different sweeps.
SweepPlan read_sweep_plan(const std::vector<std::filesystem::path>& dirs);

// For each run of `plan`, DIR/runs/<id> of the first folder in which it is finished.
// Throws InputError naming how many runs are missing and the first.
std::vector<std::filesystem::path> finished_run_dirs(const SweepPlan& plan,
                                                     const std::vector<std::filesystem::path>& dirs);

// A data row of a CSV file: its fields, and its line in the file for messages.
struct CsvRow : std::vector<std::string> {
  int line = 0;
};

// The data rows of a CSV file (core/csv.h) with `columns` fields a row, the header checked
// by its field count. Throws InputError located at the bad line (a wrong field count,
// malformed quoting).
std::vector<CsvRow> read_csv_rows(const std::filesystem::path& path, std::size_t columns);
// The same from text (`path` names it in errors).
std::vector<CsvRow> parse_csv_rows(std::string_view text, const std::filesystem::path& path, std::size_t columns);

// Field `i` of `row` as a finite number (an integer for integral T). Throws InputError
// "file:line: column: not a number ..." naming `column`.
template <typename T>
T csv_cell(const CsvRow& row, std::size_t i, const std::filesystem::path& path, std::string_view column);

}  // namespace satsim::runner
