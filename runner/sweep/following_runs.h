#pragma once
// Sweeps of car-following scenarios (docs/SWEEPS.md, "Car-following sweeps"): the
// mode-specific parts; the file format, expansion, ids, derived seeds, shards, the
// plan, resume and the cluster scripts are the gridworld machinery's.
//
// Defaults that differ from a gridworld sweep (both overridable in the sweep file):
// - every axis is paired unless `paired` is written, so all configurations share the
//   derived seeds (common random numbers: the same trainer, subjects and lead braking)
//   and the report compares them seed by seed;
// - "output.segment_logs" = false unless [set] or an axis names it: a Section 5 run's
//   24 segment logs are ~20 MB at 10 Hz, the summary carries every metric.
//
// DIR/runs/<id>/ holds the run's car-following outputs (runner/following/outputs.h), plus
//   sweep_following.csv   one row: the run's metrics (kFollowingSweepMetrics), what merge reads
//   done                  written last, as for gridworld runs
// The merge (results.csv and report.md from the runs' folders) is runner/sweep/following_merge.h.

#include <filesystem>
#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "runner/following/experiment.h"
#include "runner/sweep/file.h"
#include "runner/sweep/plan.h"
#include "runner/sweep/runs.h"

namespace satsim::runner {

// The metrics of sweep_following.csv, results.csv and the report, as summary.json names them.
inline constexpr const char* kFollowingSweepMetrics[] = {
    "danger_fraction_haptic", "danger_fraction_passive", "danger_reduction",    "wilcoxon_p",
    "subjects_better",        "collisions_haptic",       "collisions_passive",  "workload_haptic",
    "workload_passive",       "reversal_rate_haptic",    "reversal_rate_passive", "haptic_on_fraction",
    "policy_force_states",    "train_penalised_decisions"};
// The file a run writes them to, and its header line (the metrics, comma-separated).
inline constexpr const char* kFollowingSweepMetricsFile = "sweep_following.csv";
std::string following_sweep_metrics_header();

// Loads and checks every run's scenario as `satsim run` and `satsim validate` would
// (including drawing its population). Throws InputError located in the sweep file.
std::vector<config::FollowingScenario> load_following_sweep_scenarios(const SweepSpec& spec, const SweepPlan& plan);

// Runs the shard's unfinished runs into `dir` (see run_sweep). env_steps counts
// physics steps, training and test.
SweepSummary run_following_sweep(const SweepPlan& plan, const std::vector<config::FollowingScenario>& scenarios,
                                 const std::filesystem::path& dir, const SweepRunOptions& options);

// sweep_following.csv of a run: the header and one row, numbers as shortest round-trip
// text, an undefined metric (danger_reduction without passive danger) empty. Taken from
// the run's summary.json text, so the two never disagree.
std::string sweep_following_csv(const std::string& summary_json);

}  // namespace satsim::runner
