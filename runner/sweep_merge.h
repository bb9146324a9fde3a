#pragma once
// `satsim merge`: the finished runs of one sweep, gathered from one or more output
// folders (shards), as one results table and one report (docs/SWEEPS.md, "Results").
//
// results.csv  a row per run and algorithm: index, id, replicate, seed, the axis values,
//              then the pooled summary metrics of sweep_algorithms.csv (texts copied as written)
// report.md    per configuration (the axis values, the seed axis aside) and algorithm:
//              mean, sd and 95 % interval of steady path length, steady collisions and
//              convergence epoch; the unit is one world of one run (its learners pooled).
//              Paired comparisons: within a configuration of the unpaired axes, every arm
//              (paired axis values and algorithm) against the first, on the units that
//              share seed and world. Then the figures, linked.
// pictures/by_<axis>.png  each metric against each axis (runner/sweep_figures.h)
//
// Both depend only on the plan and the runs' files, so merging the shards of a sweep
// gives the same bytes as an unsharded run.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace satsim::runner {

struct SweepTables {
  std::string results_csv;
  std::string report_md;
  std::map<std::string, std::string> figures;  // pictures/by_<axis>.png -> PNG (runner/sweep_figures.h)
};

// Throws InputError when the folders hold different sweeps or a run is not finished.
SweepTables merge_sweep(const std::vector<std::filesystem::path>& dirs);

}  // namespace satsim::runner
