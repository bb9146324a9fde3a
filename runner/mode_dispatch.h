#pragma once
// The one place in runner/ that chooses between the modes, gridworld and car-following.
// Everything else in runner/ belongs to one mode or to neither, so a mode's code reads and
// changes without the other's; tests/runner/layering_test.py keeps it so. A caller with
// a scenario of either kind asks here, and gets its mode's answer.

#include <filesystem>

#include "config/scenario.h"
#include <vector>

#include "runner/sweep/file.h"
#include "runner/sweep/gridworld_merge.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {

// Runs the scenario and writes every output into `dir`, as `satsim run --out dir` would
// (no progress, no checkpoints). `threads` does not change the outputs.
void run_scenario_into(const config::ScenarioSpec& spec, int threads, const std::filesystem::path& dir);

// Builds what the scenario's run starts from — its worlds (random ones drawn) or its
// car-following population — so a file that loads but cannot run fails before it runs.
void build_run_inputs(const config::ScenarioSpec& spec);

// Loads every run's scenario of a sweep as its mode's sweep runner would (throws InputError
// at the first one that does not load).
void load_sweep_run_scenarios(const SweepSpec& spec, const SweepPlan& plan);

// `satsim merge`: the finished runs of one sweep, gathered from one or more output folders
// (shards), merged by the sweep's mode into one results table and one report (docs/SWEEPS.md,
// "Results"). Throws InputError when the folders hold different sweeps or a run is not finished.
SweepTables merge_sweep(const std::vector<std::filesystem::path>& dirs);

}  // namespace satsim::runner
