// What both sweep executors share (runner/sweep/runs.h): which runs of a shard are left
// to run, counted by hand on the 16 runs of scenarios/sweeps/tiny.toml.

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/runs.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_sweep_runs_test");

struct Tiny {
  SweepSpec spec = read_sweep_file(std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps/tiny.toml");
  SweepPlan plan = expand_sweep(spec);
  std::vector<config::GridScenario> scenarios = load_gridworld_sweep_scenarios(spec, plan);

  std::vector<PendingRun> pending(const fs::path& dir, Shard shard, std::size_t offset, SweepSummary& summary) const {
    return pending_runs(
        plan, [&](std::size_t i) { return config::ScenarioSpec(scenarios[i]); }, dir, shard, offset, summary);
  }
  std::string marker(std::size_t i) const { return run_marker(plan.runs[i], config::ScenarioSpec(scenarios[i])); }
};

std::vector<std::size_t> indices(const std::vector<PendingRun>& runs) {
  std::vector<std::size_t> out;
  for (const auto& r : runs) out.push_back(r.index);
  return out;
}

TEST(PendingRuns, TheShardTakesRunsByTheirPositionAfterTheOffset) {
  const Tiny t;
  ASSERT_EQ(t.plan.runs.size(), 16u);
  const fs::path dir = kRoot.fresh("shard");
  SweepSummary s;
  // Shard 1 of 3 alone: runs 1, 4, 7, 10, 13.
  EXPECT_EQ(indices(t.pending(dir, {1, 3}, 0, s)), (std::vector<std::size_t>{1, 4, 7, 10, 13}));
  EXPECT_EQ(s.in_shard, 5u);
  // The same plan after 2 runs of another: (i + 2) % 3 == 1 for i = 2, 5, 8, 11, 14; counts add up.
  EXPECT_EQ(indices(t.pending(dir, {1, 3}, 2, s)), (std::vector<std::size_t>{2, 5, 8, 11, 14}));
  EXPECT_EQ(s.in_shard, 10u);
  EXPECT_EQ(s.skipped, 0u);
  // Every shard leaves the plan in its folder, and the marker each run will write.
  EXPECT_EQ(read_file(dir / "sweep_plan.toml"), plan_toml(t.plan));
  EXPECT_EQ(t.pending(dir, {}, 0, s).at(3).marker, t.marker(3));
}

TEST(PendingRuns, AFinishedRunIsSkippedOnlyWithItsOwnMarker) {
  const Tiny t;
  const fs::path dir = kRoot.fresh("finished");
  for (std::size_t i : {4, 7, 10, 13}) fs::create_directories(dir / "runs" / t.plan.runs[i].id);
  write_file_atomic(dir / "runs" / t.plan.runs[4].id / "done", t.marker(4));    // finished
  write_file_atomic(dir / "runs" / t.plan.runs[7].id / "done", t.marker(8));    // another run's marker
  write_file_atomic(dir / "runs" / t.plan.runs[10].id / "done", "run = \"x\"\n");  // stale
  fs::create_directories(dir / "runs" / t.plan.runs[13].id / "done");             // not a file
  SweepSummary s;
  EXPECT_EQ(indices(t.pending(dir, {1, 3}, 0, s)), (std::vector<std::size_t>{1, 7, 10, 13}));
  EXPECT_EQ(s.in_shard, 5u);
  EXPECT_EQ(s.skipped, 1u);
}

}  // namespace
}  // namespace satsim::runner
