#pragma once
// A finished gridworld sweep run's results read back from its folder, as the experiment
// returned them (runner/sweep/results.h reads the plan and the CSV rows of either mode).

#include <array>
#include <filesystem>

#include "runner/gridworld/experiment.h"
#include "runner/sweep/results.h"

namespace satsim::runner {

// Field `i` of `row` as an algorithm name (learner/algorithm.h), else a located InputError.
learner::Algorithm csv_algorithm(const CsvRow& row, std::size_t i, const std::filesystem::path& path);

// The columns of a run's sweep_algorithms.csv, in order (written by sweep_algorithms_csv).
inline constexpr std::array<const char*, 13> kSweepAlgorithmsColumns = {
    "algorithm",          "steady_path_length", "steady_collisions",       "steady_reached_fraction",
    "convergence_epoch_mean", "worlds_converged", "worlds",                "env_steps",
    "capped_epochs",      "test_trials",        "capped_test_trials",      "steady_path_length_ci95",
    "steady_collisions_ci95"};

// A finished run's results, read from sweep_algorithms.csv, sweep_worlds.csv and
// curve.csv. Numbers were written as shortest round-trip text, so every field equals
// the experiment's, except what those files do not hold: the per-world curves,
// wall_seconds and the tables (left empty).
std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir);

}  // namespace satsim::runner
