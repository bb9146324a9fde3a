#pragma once
// Reading a sweep's results back from its output folders (docs/SWEEPS.md, "Output
// folder"): the plan, where each finished run is, and a run's results as the
// experiment returned them. `satsim merge` and `satsim bench paper` build their tables
// from these, so a table made from shards equals one made in a single process.

#include <filesystem>
#include <string>
#include <vector>

#include "runner/gridworld_experiment.h"
#include "runner/sweep_plan.h"

namespace satsim::runner {

// The plan of folders that hold one sweep (DIR/sweep_plan.toml, the same bytes in each).
// Throws InputError when a plan is missing or the folders hold different sweeps.
SweepPlan read_sweep_plan(const std::vector<std::filesystem::path>& dirs);

// For each run of `plan`, DIR/runs/<id> of the first folder in which it is finished.
// Throws InputError naming how many runs are missing and the first.
std::vector<std::filesystem::path> finished_run_dirs(const SweepPlan& plan,
                                                     const std::vector<std::filesystem::path>& dirs);

// The data rows of a CSV file with `columns` plain (unquoted) fields a row, the header
// checked by its field count. Throws InputError located at the bad line.
std::vector<std::vector<std::string>> read_csv_rows(const std::filesystem::path& path, std::size_t columns);

// A finished run's results, read from sweep_algorithms.csv, sweep_worlds.csv and
// curve.csv. Numbers were written as shortest round-trip text, so every field equals
// the experiment's, except what those files do not hold: the per-world curves,
// wall_seconds and the tables (left empty).
std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir);

}  // namespace satsim::runner
