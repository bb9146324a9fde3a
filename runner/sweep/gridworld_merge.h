#pragma once
// `satsim merge` of a gridworld sweep: its finished runs as one results table and one
// report (docs/SWEEPS.md, "Results"). merge_sweep (runner/mode_dispatch.h) gathers the runs
// from the shards and chooses this or the car-following merge (runner/sweep/following_merge.h).
//
// results.csv  a row per run and algorithm: index, id, replicate, seed, the axis values,
//              then the pooled summary metrics of sweep_algorithms.csv (texts copied as written)
// report.md    per configuration (the axis values, the seed axis aside) and algorithm:
//              mean, sd and 95 % interval of steady path length, steady collisions and
//              convergence epoch; the unit is one world of one run (its learners pooled).
//              Paired comparisons: within a configuration of the unpaired axes, every arm
//              (paired axis values and algorithm) against the first, on the units that
//              share seed and world. Then the figures, linked.
// pictures/by_<axis>.png  each metric against each axis (runner/sweep/figures.h)
//
// Both depend only on the plan and the runs' files, so merging the shards of a sweep
// gives the same bytes as an unsharded run.

#include <filesystem>
#include <vector>

#include "runner/sweep/plan.h"
#include "runner/sweep/tables.h"

namespace satsim::runner {

// The tables of a gridworld sweep from its finished runs' folders, in plan order
// (finished_run_dirs of runner/sweep/results.h).
SweepTables merge_gridworld_sweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& run_dirs);

}  // namespace satsim::runner
