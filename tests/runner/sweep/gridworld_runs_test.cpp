// Running sweeps: shards merged equal an unsharded run byte for byte (on any thread
// count), finished runs are not run again, an incomplete sweep does not merge.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <csignal>

#include "core/atomic_file.h"
#include "core/stop_request.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/experiment.h"
#include "runner/mode_dispatch.h"
#include "runner/sweep/gridworld_runs.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps/tiny.toml";

struct Tiny {
  SweepSpec spec = read_sweep_file(kTiny);
  SweepPlan plan = expand_sweep(spec);
  std::vector<config::GridScenario> scenarios = load_gridworld_sweep_scenarios(spec, plan);

  SweepSummary run(const fs::path& dir, int threads, Shard shard = {}) {
    SweepRunOptions o;
    o.threads = threads;
    o.shard = shard;
    return run_sweep(plan, scenarios, dir, o);
  }
};

const test::ScratchRoot kRoot("satsim_sweep_test");
fs::path fresh_dir(const std::string& name) { return kRoot.fresh(name); }

TEST(SweepExecution, ThreeShardsMergedEqualTheUnshardedRun) {
  Tiny t;
  const fs::path whole = fresh_dir("whole"), shared = fresh_dir("shared");
  const SweepSummary s = t.run(whole, 2);
  EXPECT_EQ(s.in_shard, 16u);
  EXPECT_EQ(s.ran, 16u);
  EXPECT_GT(s.env_steps, 0u);
  const SweepTables expected = merge_sweep({whole});
  std::vector<fs::path> separate;
  for (std::size_t i = 0; i < 3; ++i) {
    const SweepSummary si = t.run(shared, 1, {i, 3});  // three shards in one folder
    EXPECT_EQ(si.ran, i == 0 ? 6u : 5u);
    separate.push_back(fresh_dir("shard" + std::to_string(i)));
    t.run(separate.back(), 2, {i, 3});                 // and in three folders
  }
  const SweepTables one_folder = merge_sweep({shared});
  const SweepTables three_folders = merge_sweep(separate);
  EXPECT_EQ(one_folder.results_csv, expected.results_csv);
  EXPECT_EQ(one_folder.report_md, expected.report_md);
  EXPECT_EQ(three_folders.results_csv, expected.results_csv);
  EXPECT_EQ(three_folders.report_md, expected.report_md);
  // The figures, one per axis but the seed, are the same bytes from shards too.
  EXPECT_EQ(expected.figures.size(), 3u);
  EXPECT_TRUE(expected.figures.count("pictures/by_world_rc.png"));
  EXPECT_TRUE(three_folders.figures == expected.figures);
  EXPECT_NE(expected.report_md.find("](pictures/by_world_rc.png)"), std::string::npos);
  // Each run's own files are the same bytes too, whatever shard and thread count made them.
  for (const auto& r : t.plan.runs)
    EXPECT_EQ(read_file(whole / "runs" / r.id / "curve.csv"), read_file(shared / "runs" / r.id / "curve.csv"));

  // One row per run and algorithm; the replicate and seed columns come from the plan.
  const std::string& csv = expected.results_csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 17);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,id,replicate,seed,world.rc,world.random.obstacles,learner.algorithms,algorithm,steady_path_length,"
            "steady_collisions,steady_reached_fraction,convergence_epoch_mean,worlds_converged,worlds,env_steps,"
            "capped_epochs,test_trials,capped_test_trials,steady_path_length_ci95,steady_collisions_ci95");
  EXPECT_NE(csv.find("\n2,r0002-"), std::string::npos);
  EXPECT_NE(csv.find(",0.6,2,\"[\"\"softmax\"\"]\",softmax,"), std::string::npos);
  // The report pairs the algorithm arms, which share worlds and seeds: 4 configurations x 2 seeds x 2 worlds.
  EXPECT_NE(expected.report_md.find("| 0.6 | 2 | softmax − satisficing | 4 |"), std::string::npos);
  EXPECT_NE(expected.report_md.find("| 0.99 | 6 | [\"softmax\"] | softmax | 4 |"), std::string::npos);
}

TEST(SweepExecution, FinishedRunsAreNotRunAgain) {
  Tiny t;
  const fs::path dir = fresh_dir("resume");
  EXPECT_EQ(t.run(dir, 2, {0, 2}).ran, 8u);
  const SweepSummary second = t.run(dir, 2);
  EXPECT_EQ(second.skipped, 8u);
  EXPECT_EQ(second.ran, 8u);

  // A finished run is recognised by its marker: its files are left alone ...
  const fs::path run0 = dir / "runs" / t.plan.runs[0].id;
  write_file_atomic(run0 / "curve.csv", "left alone\n");
  const SweepSummary third = t.run(dir, 2);
  EXPECT_EQ(third.skipped, 16u);
  EXPECT_EQ(third.ran, 0u);
  EXPECT_EQ(read_file(run0 / "curve.csv"), "left alone\n");
  // ... and a run without it (interrupted before the marker) or with a stale one runs again.
  fs::remove(run0 / "done");
  write_file_atomic(dir / "runs" / t.plan.runs[1].id / "done", "run = \"x\"\n");
  const SweepSummary fourth = t.run(dir, 1);
  EXPECT_EQ(fourth.ran, 2u);
  EXPECT_NE(read_file(run0 / "curve.csv"), "left alone\n");
  EXPECT_EQ(read_file(run0 / "done"), run_marker(t.plan.runs[0], config::ScenarioSpec(t.scenarios[0])));
  EXPECT_EQ(run_marker(t.plan.runs[0], config::ScenarioSpec(t.scenarios[0])).substr(0, 22), "run = \"r0000-1eaae198\"");
}

TEST(SweepExecution, AResumedRunsCheckpointedLearnersAreReportedAsResumed) {
  // Run 0 stopped after its first learner, as a killed sweep leaves it: its checkpoint in
  // its run folder. Its learners are long enough (4000 epochs each, one worker) that the
  // stop, asked for when the first has finished, finds the others unfinished.
  const fs::path dir = fresh_dir("resumed_progress");
  fs::create_directories(dir);
  const fs::path file = dir / "resumed.toml";
  write_file_atomic(file, "base = \"" + std::string(SATSIM_SOURCE_DIR) + "/scenarios/paper/section4_3.toml\"\n"
                          "name = \"resumed\"\nseeds = 2\n[set]\n\"world.random.width\" = 6\n"
                          "\"world.random.height\" = 6\n\"world.random.worlds\" = 1\n\"world.random.obstacles\" = 2\n"
                          "\"experiment.learners\" = 8\n\"experiment.epochs\" = 4000\n\"experiment.test_every\" = 1000\n"
                          "\"learner.algorithms\" = [\"satisficing\"]\n\"output.pictures\" = false\n");
  const SweepSpec spec = read_sweep_file(file);
  const SweepPlan plan = expand_sweep(spec);
  const std::vector<config::GridScenario> scenarios = load_gridworld_sweep_scenarios(spec, plan);
  const fs::path run0 = dir / "out" / "runs" / plan.runs[0].id;
  fs::create_directories(run0);
  ExperimentOptions stop;
  stop.threads = 1;
  stop.checkpoint_out = run0;
  stop.progress = [](std::size_t done, std::size_t) {
    if (done >= 1) request_stop(SIGTERM);
  };
  EXPECT_THROW(run_grid_experiment(scenarios[0], stop), StopRequested);
  clear_stop_request();
  const auto left = checkpoint_left_in(run0, kGridworldMode, config::ScenarioSpec(scenarios[0]),
                                       [&](const CheckpointFile& f) {
                                         return decode_grid_checkpoint(f.payload, "checkpoint",
                                                                       grid_checkpoint_shape(scenarios[0]));
                                       });
  ASSERT_TRUE(left);
  const std::size_t resumed = count_learners(*left).finished;
  ASSERT_GE(resumed, 1u);
  ASSERT_LT(resumed, 8u);

  SweepRunOptions o;
  o.threads = 1;
  std::vector<SweepProgress> seen;
  o.progress = [&](const SweepProgress& p) { seen.push_back(p); };
  const SweepSummary resumed_sweep = run_sweep(plan, scenarios, dir / "out", o);
  EXPECT_EQ(resumed_sweep.ran, 2u);
  ASSERT_FALSE(seen.empty());
  for (const auto& p : seen) {
    EXPECT_LE(p.learners_resumed, resumed);
    EXPECT_LE(p.learners_resumed, p.learners_done);
  }
  // At the end: every learner counted once, the checkpoint's as resumed (not as made now).
  EXPECT_EQ(seen.back().learners_resumed, resumed);
  EXPECT_EQ(seen.back().learners_done, seen.back().learners_total);
  // Its steps are those taken since the checkpoint: the same sweep run whole, less the
  // checkpoint's (learners resume to the same bytes, so to the same step counts).
  SweepRunOptions whole;
  whole.threads = 2;
  const SweepSummary fresh = run_sweep(plan, scenarios, dir / "whole", whole);
  EXPECT_EQ(resumed_sweep.env_steps, fresh.env_steps - count_learners(*left).env_steps);
  EXPECT_GT(count_learners(*left).env_steps, 0u);
}

TEST(SweepExecution, AnIncompleteOrForeignSweepDoesNotMerge) {
  Tiny t;
  const fs::path dir = fresh_dir("incomplete");
  t.run(dir, 2, {1, 3});
  try {
    merge_sweep({dir});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "sweep_plan.toml").string() +
                                         ": 11 of 16 runs are not finished (first: r0000-1eaae198); run the missing "
                                         "shards (sweeping again resumes)");
  }
  const fs::path other = fresh_dir("other");
  fs::create_directories(other);
  write_file_atomic(other / "sweep_plan.toml", "name = \"other\"\n");
  try {
    merge_sweep({dir, other});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (other / "sweep_plan.toml").string() + ": a different sweep than " +
                                         (dir / "sweep_plan.toml").string() + " (or a different expansion of it)");
  }
}

// Hand-made runs: two algorithm arms on one seed and three worlds.
TEST(SweepMerge, PairedDifferencesByHand) {
  const fs::path dir = fresh_dir("hand");
  SweepPlan plan;
  plan.name = "hand";
  plan.axes = {"learner.algorithms"};
  plan.paired = plan.axes;
  SweepRun a, b;
  a.id = "r0000-aaaaaaaa";
  a.seed = 7;
  a.values = {"[\"satisficing\"]"};
  b.index = 1;
  b.id = "r0001-bbbbbbbb";
  b.seed = 7;
  b.values = {"[\"softmax\"]"};
  plan.runs = {a, b};
  fs::create_directories(dir);
  write_file_atomic(dir / "sweep_plan.toml", plan_toml(plan));
  auto write_run = [&](const SweepRun& r, const std::string& name, const std::string& worlds) {
    const fs::path d = dir / "runs" / r.id;
    fs::create_directories(d);
    write_file_atomic(d / "sweep_worlds.csv", "algorithm,world,obstacles,shortest_path,steady_path_length,"
                                              "steady_collisions,convergence_epoch\n" + worlds);
    write_file_atomic(d / "sweep_algorithms.csv", "a,b,c,d,e,f,g,h,i,j,k,l,m\n" + name + ",1,2,3,4,5,6,7,8,9,10,11,12\n");
    write_file_atomic(d / "done", "x");
  };
  write_run(a, "satisficing", "satisficing,0,5,9,10,1,100\nsatisficing,1,5,9,20,2,200\nsatisficing,2,5,9,30,3,-1\n");
  write_run(b, "softmax", "softmax,0,5,9,13,2,300\nsoftmax,1,5,9,20,2,200\nsoftmax,2,5,9,36,5,400\n");
  const SweepTables t = merge_sweep({dir});
  // Δ collisions {1, 0, 2}: mean 1, sd 1, t(0.975, 2) = 4.303 (the table's 3 decimals) -> ± 2.484. Δ convergence on the
  // two worlds where both converged {200, 0}: mean 100, sd 141.4, t(0.975, 1) = 12.71 -> ± 1271.
  // Δ path {3, 0, 6}: mean 3, ± 4.303 * 3 / sqrt(3) = 7.453.
  EXPECT_NE(t.report_md.find("| softmax − satisficing | 3 | 1 | 1 | -1.484 … 3.484 | 100 | 141.4 | -1171 … 1371 | 2 | "
                             "3 | -4.453 … 10.45 |\n"),
            std::string::npos)
      << t.report_md;
  // Per configuration: satisficing path {10, 20, 30}: mean 20, sd 10, ± 24.843; convergence over 2 units.
  EXPECT_NE(t.report_md.find("| [\"satisficing\"] | satisficing | 3 | 20 | 10 | -4.843 … 44.84 | 2 | 1 | -0.4843 … "
                             "4.484 | 150 | 70.71 | -485.3 … 785.3 | 2 | 3 | goal |\n"),
            std::string::npos)
      << t.report_md;
  EXPECT_EQ(t.results_csv.substr(t.results_csv.find('\n') + 1),
            "0,r0000-aaaaaaaa,0,7,\"[\"\"satisficing\"\"]\",satisficing,1,2,3,4,5,6,7,8,9,10,11,12\n"
            "1,r0001-bbbbbbbb,0,7,\"[\"\"softmax\"\"]\",softmax,1,2,3,4,5,6,7,8,9,10,11,12\n");
}

}  // namespace
}  // namespace satsim::runner
