#pragma once
// The one place in runner/ that chooses between the modes, gridworld and car-following.
// Everything else in runner/ belongs to one mode or to neither, so a mode's code reads and
// changes without the other's; tests/runner/layering_test.py keeps it so. A caller with
// a scenario of either kind asks here, and gets its mode's answer.

#include <filesystem>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "runner/output/run_request.h"

#include "runner/sweep/file.h"
#include "runner/sweep/gridworld_merge.h"
#include "runner/sweep/plan.h"
#include "runner/sweep/runs.h"

namespace satsim::runner {

// `satsim run`: runs the scenario as `request` asks (threads, progress, a checkpoint to
// resume), replaces request.out_dir with every output, and returns the lines to print.
std::string run_scenario(const config::ScenarioSpec& spec, const RunRequest& request);

// What `satsim run`'s progress counts (RunProgress, runner/output/run_request.h):
// "learners" or "subjects tested".
const char* run_progress_noun(const config::ScenarioSpec& spec);

// The mode a checkpoint of the scenario records: "gridworld" or "car_following".
const char* mode_name(const config::ScenarioSpec& spec);

// What the checkpoint in `out_dir` holds, in words ("12 of 120 learners finished, ...").
// Throws InputError when it cannot be read back.
std::string describe_checkpoint(const config::ScenarioSpec& spec, const std::filesystem::path& out_dir);

// The files a run reads (`file`, its scenario, and a car-following run's policy file):
// what an output folder replaced whole must not hold.
std::vector<std::filesystem::path> run_inputs(const std::string& file, const config::ScenarioSpec& spec);

// Builds what the scenario's run starts from — its worlds (random ones drawn) or its
// car-following population — so a file that loads but cannot run fails before it runs.
void build_run_inputs(const config::ScenarioSpec& spec);

// Every run's scenario of a sweep, loaded as its mode's sweep runner loads them: one list
// holds them, the other is empty.
struct SweepScenarios {
  std::vector<config::GridScenario> gridworld;
  std::vector<config::FollowingScenario> following;
};

// Loads every run's scenario of a sweep by the plan's mode (throws InputError at the first
// one that does not load).
SweepScenarios load_sweep_run_scenarios(const SweepSpec& spec, const SweepPlan& plan);

// `satsim sweep`: runs the shard's unfinished runs of `plan` into `dir` with its mode's
// sweep runner (runner/sweep/gridworld_runs.h, runner/sweep/following_runs.h).
SweepSummary run_sweep_scenarios(const SweepPlan& plan, const SweepScenarios& scenarios,
                                 const std::filesystem::path& dir, const SweepRunOptions& options);

// `satsim merge`: the finished runs of one sweep, gathered from one or more output folders
// (shards), merged by the sweep's mode into one results table and one report (docs/SWEEPS.md,
// "Results"). Throws InputError when the folders hold different sweeps or a run is not finished.
SweepTables merge_sweep(const std::vector<std::filesystem::path>& dirs);

}  // namespace satsim::runner
