#pragma once
// Running a sweep's runs, resumably (docs/SWEEPS.md, "Output folder").
//
// DIR/sweep_plan.toml       every run of the sweep (all shards), see sweep_plan.h
// DIR/runs/<id>/...         the run's outputs (gridworld_outputs.h), plus
//   sweep_worlds.csv        a row per algorithm and world (what merge reads)
//   sweep_algorithms.csv    a row per algorithm, pooled over worlds
//   done                    written last: the run id and the hash of its effective scenario
//
// A run whose `done` matches its id and scenario is not run again, so an interrupted
// sweep resumes where it stopped, and a changed base scenario reruns what it changed.
// Runs go in parallel, each on threads / workers threads; a run's outputs depend on
// its scenario only, never on the thread counts.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "runner/gridworld_experiment.h"
#include "runner/sweep_plan.h"

namespace satsim::runner {

struct SweepProgress {
  std::size_t done = 0;      // runs finished in this call
  std::size_t pending = 0;   // runs this call has to run
  double elapsed_s = 0;
  // Gridworld sweeps: learners finished and in all of this call's runs, so that progress
  // moves within a run too (0 and 0 for car-following sweeps).
  std::size_t learners_done = 0, learners_total = 0;
  // Gridworld sweeps: seconds left, weighted by each algorithm's measured cost per learner
  // (runner/sweep_eta.h); empty until a learner has been measured, or for car-following.
  std::optional<double> eta_s = std::nullopt;
};

struct SweepRunOptions {
  int threads = 1;
  Shard shard;
  // Called from the calling thread about every 200 ms and once at the end.
  std::function<void(const SweepProgress&)> progress;
};

struct SweepSummary {
  std::size_t in_shard = 0, ran = 0, skipped = 0;
  std::uint64_t env_steps = 0;  // of the runs run now
  double wall_s = 0;
};

// Runs the shard's unfinished runs of `plan` (scenarios[i] is run i's) into `dir`.
SweepSummary run_sweep(const SweepPlan& plan, const std::vector<config::GridScenario>& scenarios,
                       const std::filesystem::path& dir, const SweepRunOptions& options);

// One of several sweeps run as one (satsim bench paper: Sections 4.2/4.4 and 4.3).
struct SweepPart {
  const SweepPlan* plan = nullptr;
  const std::vector<config::GridScenario>* scenarios = nullptr;
  std::filesystem::path dir;  // the part's own output folder
};

// Runs the parts' unfinished runs in one pool of workers, so that no core idles
// between parts. The runs are taken as concatenated in part order: the shard applies
// to a run's position in the concatenation, so any N spreads every part's runs evenly.
SweepSummary run_sweeps(const std::vector<SweepPart>& parts, const SweepRunOptions& options);

// Text of a run's `done` marker, and whether `dir` holds a finished run with it.
std::string run_marker(const SweepRun& run, const config::GridScenario& scenario);
bool run_finished(const std::filesystem::path& run_dir, const std::string& marker);

std::string sweep_worlds_csv(const std::vector<AlgorithmResult>& results);
std::string sweep_algorithms_csv(const std::vector<AlgorithmResult>& results);

}  // namespace satsim::runner
