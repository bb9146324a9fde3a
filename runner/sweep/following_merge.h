#pragma once
// `satsim merge` of a car-following sweep (docs/SWEEPS.md, "Car-following sweeps"): its
// finished runs as one results table and one report. merge_sweep (runner/mode_dispatch.h)
// gathers the runs from the shards and chooses this or the gridworld merge
// (runner/sweep/gridworld_merge.h).
//
// results.csv: a row per run, index, id, replicate, seed, the axis values, the metrics
// (kFollowingSweepMetrics, as each run's sweep_following.csv has them).
// report.md: per configuration (runs that differ only by seed) the mean, sd and 95 %
// interval (Student t) of each metric across seeds; paired comparisons of each
// configuration against the first of its group (the unpaired axes' values) on the runs
// that share a seed: mean difference, its 95 % interval, Wilcoxon signed-rank p.
// Wall-clock figures stay out of both (each run's summary.json and the sweep's stdout
// have them), so the tables are the same bytes for any sharding and thread count.

#include <filesystem>
#include <vector>

#include "runner/sweep/plan.h"
#include "runner/sweep/tables.h"

namespace satsim::runner {

// results.csv and report.md from the plan and each run's folder (run_dirs[i] is run i's).
SweepTables merge_following_sweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& run_dirs);

}  // namespace satsim::runner
