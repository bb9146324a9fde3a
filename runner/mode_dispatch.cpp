#include "runner/mode_dispatch.h"

#include <variant>

#include "runner/following/experiment.h"
#include "runner/following/outputs.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/outputs.h"
#include "runner/sweep/following_runs.h"
#include "runner/sweep/gridworld_merge.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/results.h"

namespace satsim::runner {

void run_scenario_into(const config::ScenarioSpec& spec, int threads, const std::filesystem::path& dir) {
  if (const auto* grid = std::get_if<config::GridScenario>(&spec)) {
    ExperimentOptions eo;
    eo.threads = threads;
    gridworld_outputs(*grid, run_grid_experiment(*grid, eo)).write_to(dir);
  } else {
    const auto& f = std::get<config::FollowingScenario>(spec);
    FollowingOptions fo;
    fo.threads = threads;
    following_outputs(f, run_following(f, fo)).write_to(dir);
  }
}

void build_run_inputs(const config::ScenarioSpec& spec) {
  if (const auto* grid = std::get_if<config::GridScenario>(&spec))
    (void)build_worlds(*grid);
  else
    (void)following_population(std::get<config::FollowingScenario>(spec));
}

void load_sweep_run_scenarios(const SweepSpec& spec, const SweepPlan& plan) {
  if (plan.mode == kFollowingMode)
    (void)load_following_sweep_scenarios(spec, plan);
  else
    (void)load_gridworld_sweep_scenarios(spec, plan);
}

SweepTables merge_sweep(const std::vector<std::filesystem::path>& dirs) {
  const SweepPlan plan = read_sweep_plan(dirs);
  const std::vector<std::filesystem::path> run_dirs = finished_run_dirs(plan, dirs);
  if (plan.mode == kFollowingMode) return merge_following_sweep(plan, run_dirs);
  return merge_gridworld_sweep(plan, run_dirs);
}

}  // namespace satsim::runner
