// Reading a sweep's results back: a run's files give back the experiment's results
// exactly, and several sweeps run as one are sharded over their concatenated runs.

#include <gtest/gtest.h>

#include <unistd.h>

#include <functional>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/mode_dispatch.h"
#include "runner/sweep/gridworld_results.h"
#include "runner/sweep/gridworld_runs.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps/tiny.toml";

const test::ScratchRoot kRoot("satsim_sweep_results");

TEST(SweepResults, ARunsFilesGiveBackTheExperimentsResultsExactly) {
  const fs::path tmp = kRoot.fresh_for_test();
  const SweepSpec spec = read_sweep_file(kTiny);
  const SweepPlan plan = expand_sweep(spec);
  const auto scenarios = load_gridworld_sweep_scenarios(spec, plan);
  SweepRunOptions o;
  o.shard = {5, 16};  // run 5 only: rc 0.6, 6 obstacles, satisficing, replicate 1
  run_sweep(plan, scenarios, tmp, o);
  const auto expected = run_grid_experiment(scenarios[5], ExperimentOptions{});
  const auto got = read_run_results(tmp / "runs" / plan.runs[5].id);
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
  const fs::path tmp = kRoot.fresh_for_test();
  const SweepSpec spec = read_sweep_file(kTiny);
  const SweepPlan plan = expand_sweep(spec);
  const auto scenarios = load_gridworld_sweep_scenarios(spec, plan);
  const std::vector<SweepPart> parts = {{&plan, &scenarios, tmp / "a"}, {&plan, &scenarios, tmp / "b"}};
  SweepRunOptions o;
  o.threads = 2;
  o.shard = {1, 3};
  // Part a holds positions 0-15, part b 16-31: shard 1 of 3 is a's runs 1, 4, ..., 13 and b's 0, 3, ..., 15.
  const SweepSummary s = run_sweeps(parts, o);
  EXPECT_EQ(s.in_shard, 11u);
  EXPECT_EQ(s.ran, 11u);
  for (const auto& r : plan.runs) {
    EXPECT_EQ(fs::exists(tmp / "a" / "runs" / r.id / "done"), r.index % 3 == 1) << r.id;
    EXPECT_EQ(fs::exists(tmp / "b" / "runs" / r.id / "done"), r.index % 3 == 0) << r.id;
  }
  for (std::size_t i : {0u, 2u}) run_sweeps(parts, {2, {i, 3}, {}});
  EXPECT_EQ(finished_run_dirs(plan, {tmp / "a"}).size(), 16u);
  EXPECT_EQ(merge_sweep({tmp / "a"}).report_md, merge_sweep({tmp / "b"}).report_md);
}


std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }

// Every cell a merge reads is located when it is bad: file, line and column name.
TEST(SweepResultsCsv, BadCellsAreLocatedByLineAndColumn) {
  const fs::path tmp = kRoot.fresh_for_test();
  fs::create_directories(tmp);
  const fs::path f = tmp / "sweep_worlds.csv";
  const std::string header =
      "algorithm,world,obstacles,shortest_path,steady_path_length,steady_collisions,convergence_epoch\n";
  auto write = [&](const std::string& rows) { write_file_atomic(f, header + rows); };
  const std::string p = f.string();
  write("satisficing,0,6,8,9.5,0.25,120\nsatisficing,1,6,8,nan,0.25,120\n");
  auto rows = read_csv_rows(f, 7);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 3);
  EXPECT_EQ(csv_cell<double>(rows[0], 4, f, "steady_path_length"), 9.5);
  EXPECT_EQ(error_of([&] { csv_cell<double>(rows[1], 4, f, "steady_path_length"); }),
            p + ":3: steady_path_length: not a finite number: 'nan'");
  EXPECT_EQ(error_of([&] { csv_cell<int>(rows[0], 4, f, "world"); }), p + ":2: world: not an integer: '9.5'");
  write("sarsa,0,6,8,9.5,0.25,120\n");
  rows = read_csv_rows(f, 7);
  EXPECT_EQ(error_of([&] { csv_algorithm(rows[0], 0, f); }), p + ":2: algorithm: unknown algorithm 'sarsa'");
  write("satisficing,0,6,8,9.5,0.25\n");
  EXPECT_EQ(error_of([&] { read_csv_rows(f, 7); }), p + ":2:1: expected 7 columns, found 6");
  write("\"satisficing\",0,6,8,9.5,0.25,120\n");  // RFC 4180 quoting (core/csv.h), as csv_field writes it
  EXPECT_EQ(read_csv_rows(f, 7).at(0).at(0), "satisficing");
  write("\"satisficing,0,6,8,9.5,0.25,120\n");
  EXPECT_EQ(error_of([&] { read_csv_rows(f, 7); }), p + ":2:1: unterminated quoted field");
  write_file_atomic(f, "");
  EXPECT_EQ(error_of([&] { read_csv_rows(f, 7); }), p + ":1: empty file: expected a header row");
}

TEST(SweepResultsCsv, MergeRefusesANanInARunsWorldsWithItsLine) {
  const fs::path tmp = kRoot.fresh_for_test();
  const SweepSpec spec = read_sweep_file(kTiny);
  const SweepPlan plan = expand_sweep(spec);
  run_sweep(plan, load_gridworld_sweep_scenarios(spec, plan), tmp, SweepRunOptions{});
  const fs::path worlds = tmp / "runs" / plan.runs[0].id / "sweep_worlds.csv";
  std::string text = read_file(worlds);
  const std::size_t line3 = text.find('\n', text.find('\n') + 1) + 1;  // the second data row
  std::size_t at = line3;
  for (int comma = 0; comma < 4; ++comma) at = text.find(',', at) + 1;
  text.replace(at, text.find(',', at) - at, "nan");
  write_file_atomic(worlds, text);
  EXPECT_EQ(error_of([&] { merge_sweep({tmp}); }),
            worlds.string() + ":3: steady_path_length: not a finite number: 'nan'");
}

}  // namespace
}  // namespace satsim::runner
