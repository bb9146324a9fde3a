#pragma once
// A finished gridworld sweep run's results read back from its folder, as the experiment
// returned them (runner/sweep/results.h reads the plan and the CSV rows of either mode).

#include <array>
#include <filesystem>
#include <string_view>

#include "runner/gridworld/experiment.h"
#include "runner/gridworld/result_columns.h"
#include "runner/sweep/results.h"

namespace satsim::runner {

// Field `i` of `row` as an algorithm name (learner/algorithm.h), else a located InputError.
learner::Algorithm csv_algorithm(const CsvRow& row, std::size_t i, const std::filesystem::path& path);

// The columns of a run's sweep_algorithms.csv, in order, "algorithm" first.
inline constexpr std::size_t kSweepAlgorithmsColumnCount = 1 + kAlgorithmColumns.size();
std::string_view sweep_algorithms_column(std::size_t i);

// A finished run's results, read from sweep_algorithms.csv, sweep_worlds.csv and
// curve.csv. Numbers were written as shortest round-trip text, so every field equals
// the experiment's, except what those files do not hold: the per-world curves,
// wall_seconds and the tables (left empty).
std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir);

}  // namespace satsim::runner
