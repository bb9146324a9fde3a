#pragma once
// Running a gridworld sweep's runs, resumably (docs/SWEEPS.md, "Output folder").
//
// DIR/sweep_plan.toml       every run of the sweep (all shards), see runner/sweep/plan.h
// DIR/runs/<id>/...         the run's outputs (runner/gridworld/outputs.h), plus
//   sweep_worlds.csv        a row per algorithm and world (what merge reads)
//   sweep_algorithms.csv    a row per algorithm, pooled over worlds
//   done                    written last: the run id and the hash of its effective scenario
//
// A run whose `done` matches its id and scenario is not run again, so an interrupted
// sweep resumes where it stopped, and a changed base scenario reruns what it changed.
// Runs go in parallel, each on threads / workers threads; a run's outputs depend on
// its scenario only, never on the thread counts.

#include <filesystem>
#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "runner/gridworld/experiment.h"
#include "runner/sweep/plan.h"
#include "runner/sweep/runs.h"

namespace satsim::runner {

// Loads the scenario of every run, so that a bad override fails before anything runs.
// Errors that come from an axis or a [set] value are located at it in the sweep file
// and name the run. Throws InputError (also for a base scenario that is not a gridworld).
std::vector<config::GridScenario> load_gridworld_sweep_scenarios(const SweepSpec& spec, const SweepPlan& plan);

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

// sweep_algorithms.csv: a row per algorithm (runner/gridworld/result_columns.h kAlgorithmColumns).
std::string sweep_algorithms_csv(const std::vector<AlgorithmResult>& results);

}  // namespace satsim::runner
