// Reading a sweep's results back: a run's files give back the experiment's results
// exactly, and several sweeps run as one are sharded over their concatenated runs.

#include <gtest/gtest.h>

#include <unistd.h>

#include "runner/sweep_execution.h"
#include "runner/sweep_merge.h"
#include "runner/sweep_results.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps/tiny.toml";

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("satsim_sweep_results_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

TEST(SweepResults, ARunsFilesGiveBackTheExperimentsResultsExactly) {
  const TempDir tmp;
  const SweepSpec spec = read_sweep_file(kTiny);
  const SweepPlan plan = expand_sweep(spec);
  const auto scenarios = load_sweep_scenarios(spec, plan);
  SweepRunOptions o;
  o.shard = {5, 16};  // run 5 only: rc 0.6, 6 obstacles, satisficing, replicate 1
  run_sweep(plan, scenarios, tmp.path, o);
  const auto expected = run_grid_experiment(scenarios[5], ExperimentOptions{});
  const auto got = read_run_results(tmp.path / "runs" / plan.runs[5].id);
  ASSERT_EQ(got.size(), 1u);
  ASSERT_EQ(expected.size(), 1u);
  const AlgorithmResult &e = expected[0], &g = got[0];
  EXPECT_EQ(g.algorithm, learner::Algorithm::Satisficing);
  EXPECT_EQ(g.steady_path_length, e.steady_path_length);  // exact: shortest round-trip text
  EXPECT_EQ(g.steady_collisions, e.steady_collisions);
  EXPECT_EQ(g.steady_reached_fraction, e.steady_reached_fraction);
  EXPECT_EQ(g.convergence_epoch_mean, e.convergence_epoch_mean);
  EXPECT_EQ(g.worlds_converged, e.worlds_converged);
  EXPECT_EQ(g.env_steps, e.env_steps);
  EXPECT_EQ(g.capped_epochs, e.capped_epochs);
  EXPECT_EQ(g.test_trials, e.test_trials);
  EXPECT_EQ(g.capped_test_trials, e.capped_test_trials);
  EXPECT_EQ(g.steady_path_length_ci95, e.steady_path_length_ci95);
  EXPECT_EQ(g.steady_collisions_ci95, e.steady_collisions_ci95);
  ASSERT_EQ(g.worlds.size(), 2u);
  for (std::size_t w = 0; w < 2; ++w) {
    EXPECT_EQ(g.worlds[w].world, static_cast<int>(w));
    EXPECT_EQ(g.worlds[w].obstacles, 6);
    EXPECT_EQ(g.worlds[w].shortest_path, e.worlds[w].shortest_path);
    EXPECT_EQ(g.worlds[w].steady_path_length, e.worlds[w].steady_path_length);
    EXPECT_EQ(g.worlds[w].steady_collisions, e.worlds[w].steady_collisions);
    EXPECT_EQ(g.worlds[w].convergence_epoch, e.worlds[w].convergence_epoch);
  }
  ASSERT_EQ(g.curve.size(), 15u);  // a test point after every 20 of the 300 epochs
  ASSERT_EQ(g.curve.size(), e.curve.size());
  for (std::size_t i = 0; i < g.curve.size(); ++i) {
    EXPECT_EQ(g.curve[i].epoch, e.curve[i].epoch);
    EXPECT_EQ(g.curve[i].path_length_mean, e.curve[i].path_length_mean);
    EXPECT_EQ(g.curve[i].collisions_ci95, e.curve[i].collisions_ci95);
    EXPECT_EQ(g.curve[i].exploration_set_mean, e.curve[i].exploration_set_mean);
  }
}

TEST(SweepResults, SweepsRunAsOneAreShardedOverTheirConcatenatedRuns) {
  const TempDir tmp;
  const SweepSpec spec = read_sweep_file(kTiny);
  const SweepPlan plan = expand_sweep(spec);
  const auto scenarios = load_sweep_scenarios(spec, plan);
  const std::vector<SweepPart> parts = {{&plan, &scenarios, tmp.path / "a"}, {&plan, &scenarios, tmp.path / "b"}};
  SweepRunOptions o;
  o.threads = 2;
  o.shard = {1, 3};
  // Part a holds positions 0-15, part b 16-31: shard 1 of 3 is a's runs 1, 4, ..., 13 and b's 0, 3, ..., 15.
  const SweepSummary s = run_sweeps(parts, o);
  EXPECT_EQ(s.in_shard, 11u);
  EXPECT_EQ(s.ran, 11u);
  for (const auto& r : plan.runs) {
    EXPECT_EQ(fs::exists(tmp.path / "a" / "runs" / r.id / "done"), r.index % 3 == 1) << r.id;
    EXPECT_EQ(fs::exists(tmp.path / "b" / "runs" / r.id / "done"), r.index % 3 == 0) << r.id;
  }
  for (std::size_t i : {0u, 2u}) run_sweeps(parts, {2, {i, 3}, {}});
  EXPECT_EQ(finished_run_dirs(plan, {tmp.path / "a"}).size(), 16u);
  EXPECT_EQ(merge_sweep({tmp.path / "a"}).report_md, merge_sweep({tmp.path / "b"}).report_md);
}

}  // namespace
}  // namespace satsim::runner
