#include "runner/mode_dispatch.h"

#include <variant>

#include "runner/following/experiment.h"
#include "runner/following/outputs.h"
#include "runner/following/run.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/run.h"
#include "runner/output/run_folder.h"
#include "runner/sweep/following_merge.h"
#include "runner/sweep/following_runs.h"
#include "runner/sweep/gridworld_merge.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/results.h"

namespace satsim::runner {

std::string run_scenario(const config::ScenarioSpec& spec, const RunRequest& request) {
  if (const auto* grid = std::get_if<config::GridScenario>(&spec)) return run_gridworld_scenario(*grid, request);
  return run_following_scenario(std::get<config::FollowingScenario>(spec), request);
}

const char* run_progress_noun(const config::ScenarioSpec& spec) {
  return std::holds_alternative<config::GridScenario>(spec) ? "learners" : "subjects tested";
}

const char* mode_name(const config::ScenarioSpec& spec) {
  return std::holds_alternative<config::GridScenario>(spec) ? kGridworldMode : kFollowingMode;
}

std::string describe_checkpoint(const config::ScenarioSpec& spec, const std::filesystem::path& out_dir) {
  const CheckpointFile f = read_checkpoint_for(out_dir, mode_name(spec), scenario_hash(spec));
  const std::string path = checkpoint_state_path(out_dir).string();
  if (const auto* grid = std::get_if<config::GridScenario>(&spec)) return describe_gridworld_checkpoint(*grid, f, path);
  return describe_following_checkpoint_file(std::get<config::FollowingScenario>(spec), f, path, out_dir);
}

std::vector<std::filesystem::path> run_inputs(const std::string& file, const config::ScenarioSpec& spec) {
  std::vector<std::filesystem::path> inputs{file};
  if (const auto* f = std::get_if<config::FollowingScenario>(&spec))
    if (!f->phases.policy_file.empty()) inputs.emplace_back(f->phases.policy_file);
  return inputs;
}

void build_run_inputs(const config::ScenarioSpec& spec) {
  if (const auto* grid = std::get_if<config::GridScenario>(&spec))
    (void)build_worlds(*grid);
  else
    (void)following_population(std::get<config::FollowingScenario>(spec));
}

SweepScenarios load_sweep_run_scenarios(const SweepSpec& spec, const SweepPlan& plan) {
  SweepScenarios out;
  if (plan.mode == kFollowingMode)
    out.following = load_following_sweep_scenarios(spec, plan);
  else
    out.gridworld = load_gridworld_sweep_scenarios(spec, plan);
  return out;
}

SweepSummary run_sweep_scenarios(const SweepPlan& plan, const SweepScenarios& scenarios,
                                 const std::filesystem::path& dir, const SweepRunOptions& options) {
  if (plan.mode == kFollowingMode) return run_following_sweep(plan, scenarios.following, dir, options);
  return run_sweep(plan, scenarios.gridworld, dir, options);
}

SweepTables merge_sweep(const std::vector<std::filesystem::path>& dirs) {
  const SweepPlan plan = read_sweep_plan(dirs);
  const std::vector<std::filesystem::path> run_dirs = finished_run_dirs(plan, dirs);
  if (plan.mode == kFollowingMode) return merge_following_sweep(plan, run_dirs);
  return merge_gridworld_sweep(plan, run_dirs);
}

}  // namespace satsim::runner
