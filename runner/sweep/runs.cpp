#include "runner/sweep/runs.h"

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/rng.h"

namespace satsim::runner {

std::string run_marker(const SweepRun& run, const config::ScenarioSpec& scenario) {
  const std::string effective = config::effective_scenario_toml(scenario);
  return "run = \"" + run.id + "\"\nscenario = \"" + hex64(fnv1a64(effective)) + "\"\n";
}

bool run_finished(const std::filesystem::path& run_dir, const std::string& marker) {
  const auto path = run_dir / "done";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return read_file(path) == marker;
  } catch (const InputError&) {
    return false;
  }
}

std::vector<PendingRun> pending_runs(const SweepPlan& plan,
                                     const std::function<config::ScenarioSpec(std::size_t)>& scenario_of,
                                     const std::filesystem::path& dir, const Shard& shard, std::size_t offset,
                                     SweepSummary& summary) {
  std::filesystem::create_directories(dir / "runs");
  write_file_atomic(dir / "sweep_plan.toml", plan_toml(plan));
  std::vector<PendingRun> pending;
  for (const auto& run : plan.runs) {
    if (!shard.contains(offset + run.index)) continue;
    ++summary.in_shard;
    std::string marker = run_marker(run, scenario_of(run.index));
    if (run_finished(dir / "runs" / run.id, marker))
      ++summary.skipped;
    else
      pending.push_back({run.index, std::move(marker)});
  }
  return pending;
}

}  // namespace satsim::runner
