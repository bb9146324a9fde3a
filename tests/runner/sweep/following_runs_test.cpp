// Car-following sweeps (runner/sweep/following_runs.h): expansion with the mode's defaults,
// shards merged equal an unsharded run and 1 and 2 threads give the same bytes, a run's
// metrics row equals its summary.json, errors located in the sweep file. The merge's
// statistics by hand: following_merge_test.cpp.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/number_text.h"
#include "core/rng.h"
#include "runner/gridworld/outputs.h"
#include "runner/mode_dispatch.h"
#include "runner/sweep/following_runs.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
const fs::path kSweeps = fs::path(SATSIM_SOURCE_DIR) / "scenarios" / "sweeps";

struct Tiny {
  SweepSpec spec = read_sweep_file(kSweeps / "following_tiny.toml");
  SweepPlan plan = expand_sweep(spec);
  std::vector<config::FollowingScenario> scenarios = load_following_sweep_scenarios(spec, plan);

  SweepSummary run(const fs::path& dir, int threads, Shard shard = {}) {
    SweepRunOptions o;
    o.threads = threads;
    o.shard = shard;
    return run_following_sweep(plan, scenarios, dir, o);
  }
};

const test::ScratchRoot kRoot("satsim_sweep_following_test");
fs::path fresh_dir(const std::string& name) { return kRoot.fresh(name); }

std::string error_of(const std::string& text) {
  try {
    const SweepSpec spec = read_sweep_text(text, "s.toml", kSweeps);
    const SweepPlan plan = expand_sweep(spec);
    (void)load_following_sweep_scenarios(spec, plan);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FollowingSweepPlan, EveryAxisPairedAndSegmentLogsOffByDefault) {
  const Tiny t;
  EXPECT_EQ(t.plan.mode, "car_following");
  ASSERT_EQ(t.plan.runs.size(), 4u);  // 2 force levels x 2 seeds
  EXPECT_EQ(t.plan.paired, std::vector<std::string>{"pedal.haptic_forces_N"});
  EXPECT_EQ(t.plan.runs[0].values, std::vector<std::string>{"[0, 10, 25]"});
  EXPECT_EQ(t.plan.runs[2].values, std::vector<std::string>{"[0, 5, 10]"});
  // Both configurations get the same two derived seeds (common random numbers) ...
  EXPECT_EQ(t.plan.runs[0].seed, t.plan.runs[2].seed);
  EXPECT_EQ(t.plan.runs[1].seed, t.plan.runs[3].seed);
  EXPECT_NE(t.plan.runs[0].seed, t.plan.runs[1].seed);
  // ... by the documented rule: no unpaired axis, so the coordinates are empty text.
  EXPECT_EQ(t.plan.runs[1].seed, derive_seed(1 ^ fnv1a64(""), 1) & 0x7fffffffffffffffULL);
  // The sweep default comes first, then [set], the axis, the seed.
  ASSERT_EQ(t.plan.runs[0].overrides.size(), 6u);
  EXPECT_EQ(t.plan.runs[0].overrides[0].key_path, "output.segment_logs");
  EXPECT_EQ(t.plan.runs[0].overrides[0].value_text, "false");
  EXPECT_EQ(t.plan.runs[0].overrides[4].key_path, "pedal.haptic_forces_N");
  EXPECT_FALSE(t.scenarios[0].output.segment_logs);
  EXPECT_EQ(t.scenarios[2].pedal.haptic_forces_N[2], 10.0);
  EXPECT_EQ(t.scenarios[3].seed, t.plan.runs[3].seed);
  EXPECT_EQ(t.scenarios[0].phases.subjects, 2);
  // The plan file keeps the mode for merge.
  EXPECT_EQ(read_plan_toml(plan_toml(t.plan), "p.toml").mode, "car_following");
  EXPECT_EQ(read_plan_toml("name = \"old\"\naxes = []\npaired = []\n", "p.toml").mode, "gridworld");
}

TEST(FollowingSweepPlan, TheSweepFileOverridesTheDefaults) {
  const std::string text = "base = \"../following/section5.toml\"\npaired = []\n[set]\n\"output.segment_logs\" = true\n"
                           "[axes]\n\"learner.gamma\" = [0.95, 0.5]\n";
  const SweepSpec spec = read_sweep_text(text, "s.toml", kSweeps);
  const SweepPlan plan = expand_sweep(spec);
  EXPECT_TRUE(plan.paired.empty());
  EXPECT_NE(plan.runs[0].seed, plan.runs[1].seed);  // gamma now enters the seed
  EXPECT_EQ(plan.runs[0].overrides.front().key_path, "output.segment_logs");
  EXPECT_EQ(plan.runs[0].overrides.front().value_text, "true");
  EXPECT_TRUE(load_following_sweep_scenarios(spec, plan)[1].output.segment_logs);
}

TEST(FollowingSweepPlan, ShippedSweepsExpandAndValidate) {
  const SweepSpec seeds = read_sweep_file(kSweeps / "section5_seeds.toml");
  const SweepPlan ps = expand_sweep(seeds);
  EXPECT_EQ(ps.runs.size(), 8u);
  EXPECT_EQ(load_following_sweep_scenarios(seeds, ps)[7].simulation.train_duration_s, 900.0);
  // A full grid: 2 x 2 x 2 configurations x 8 seeds, all on the same 8 seeds.
  const SweepSpec factors = read_sweep_file(kSweeps / "section5_factors.toml");
  const SweepPlan pf = expand_sweep(factors);
  ASSERT_EQ(pf.runs.size(), 64u);
  EXPECT_EQ(pf.paired, pf.axes);
  for (std::size_t i = 0; i < 64; ++i) EXPECT_EQ(pf.runs[i].seed, pf.runs[i % 8].seed);
  EXPECT_EQ(pf.runs[8].values, (std::vector<std::string>{"0.001", "false", "0.5"}));
  const auto s = load_following_sweep_scenarios(factors, pf);
  EXPECT_EQ(s[63].learner.params.tremble_H, 0.0);
  EXPECT_TRUE(s[63].phases.train.distracted);
  EXPECT_EQ(s[63].learner.params.gamma, 0.5);
  EXPECT_EQ(s[0].learner.params.gamma, 0.95);
}

TEST(FollowingSweepPlan, BadKeysAndValuesAreLocatedInTheSweepFile) {
  const std::string base = "base = \"../following/section5.toml\"\n[axes]\n";
  // The error points at the value of the run that failed (the first run for an unknown key).
  EXPECT_EQ(error_of(base + "\"pedal.haptic_force_N\" = [[0, 10, 25], [0, 5, 10]]\n"),
            "s.toml:3:27: pedal.haptic_force_N: unknown key (did you mean 'haptic_forces_N'?) (run r0000-cbd8bd4f)");
  EXPECT_EQ(error_of(base + "\"learner.gamma\" = [0.95, 2]\n"),
            "s.toml:3:26: learner.gamma: must be in [0, 1], got 2 (run r0001-bf10bd25)");
  EXPECT_EQ(error_of(base + "\"pedal.haptic_forces_N\" = [[0, 10, 25], [0, 5]]\n"),
            "s.toml:3:41: pedal.haptic_forces_N: must have 3 numbers, got 2 (run r0001-6dd12ca0)");
}

TEST(FollowingSweep, ThreeShardsMergedEqualTheUnshardedRunOnAnyThreadCount) {
  Tiny t;
  const fs::path one = fresh_dir("one"), two = fresh_dir("two"), shared = fresh_dir("shared");
  const SweepSummary s1 = t.run(one, 1);
  EXPECT_EQ(s1.ran, 4u);
  // 60 s of training and 2 x 2 x 60 s of test at 120 Hz, per run.
  EXPECT_EQ(s1.env_steps, 4u * 300u * 120u);
  t.run(two, 2);
  const SweepTables expected = merge_sweep({one});
  const SweepTables on_two = merge_sweep({two});
  EXPECT_EQ(on_two.results_csv, expected.results_csv);
  EXPECT_EQ(on_two.report_md, expected.report_md);
  std::vector<fs::path> separate;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t.run(shared, 1, {i, 3}).ran, i == 0 ? 2u : 1u);
    separate.push_back(fresh_dir("shard" + std::to_string(i)));
    t.run(separate.back(), 2, {i, 3});
  }
  for (const auto& m : {merge_sweep({shared}), merge_sweep(separate)}) {
    EXPECT_EQ(m.results_csv, expected.results_csv);
    EXPECT_EQ(m.report_md, expected.report_md);
  }
  for (const auto& r : t.plan.runs)
    for (const char* f : {"sweep_following.csv", "policy.csv", "tables/pedal.tables", "logs/train.csv", "done"}) {
      SCOPED_TRACE(r.id + "/" + f);
      EXPECT_EQ(read_file(one / "runs" / r.id / f), read_file(two / "runs" / r.id / f));
      EXPECT_EQ(read_file(one / "runs" / r.id / f), read_file(separate[r.index % 3] / "runs" / r.id / f));
    }
  // Segment logs are off by default; the summary is there.
  EXPECT_FALSE(fs::exists(one / "runs" / t.plan.runs[0].id / "logs" / "subject_01_haptic.csv"));
  EXPECT_TRUE(fs::exists(one / "runs" / t.plan.runs[0].id / "summary.json"));

  // A row per run: the plan's columns, the axis value, then the run's metrics as summary.json has them.
  const std::string& csv = expected.results_csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,id,replicate,seed,pedal.haptic_forces_N,danger_fraction_haptic,danger_fraction_passive,"
            "danger_reduction,wilcoxon_p,subjects_better,collisions_haptic,collisions_passive,workload_haptic,"
            "workload_passive,reversal_rate_haptic,reversal_rate_passive,haptic_on_fraction,policy_force_states,"
            "train_penalised_decisions");
  const SweepRun& r3 = t.plan.runs[3];
  const auto j = nlohmann::json::parse(read_file(one / "runs" / r3.id / "summary.json"));
  const std::string row3 = "3," + r3.id + ",1," + std::to_string(r3.seed) + ",\"[0, 5, 10]\"," +
                           shortest_number(j["danger_fraction_haptic"].get<double>()) + "," +
                           shortest_number(j["danger_fraction_passive"].get<double>()) + ",";
  EXPECT_NE(csv.find("\n" + row3), std::string::npos) << csv;
  EXPECT_EQ(csv.find("real_time_factor"), std::string::npos);
  // Each configuration's two seeds, and the one comparison between them.
  EXPECT_NE(expected.report_md.find("| [0, 5, 10] | danger_fraction_haptic | 2 |"), std::string::npos);
  EXPECT_NE(expected.report_md.find("| pedal.haptic_forces_N [0, 10, 25] → [0, 5, 10] | haptic_on_fraction | 2 |"),
            std::string::npos)
      << expected.report_md;
}

TEST(FollowingSweep, FinishedRunsAreNotRunAgain) {
  Tiny t;
  const fs::path dir = fresh_dir("resume");
  EXPECT_EQ(t.run(dir, 2, {1, 2}).ran, 2u);
  const SweepSummary again = t.run(dir, 2);
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(again.ran, 2u);
  EXPECT_EQ(read_file(dir / "runs" / t.plan.runs[0].id / "done"), run_marker(t.plan.runs[0], config::ScenarioSpec(t.scenarios[0])));
  EXPECT_EQ(t.run(dir, 1).ran, 0u);
}

TEST(FollowingSweep, MetricsRowFromTheSummary) {
  const std::string summary = R"({"danger_fraction_haptic": 0.25, "danger_fraction_passive": 0.1,
    "danger_reduction": null, "wilcoxon_p": 1.0, "subjects_better": 3, "collisions_haptic": 0,
    "collisions_passive": 12, "workload_haptic": 1.5, "workload_passive": 2, "reversal_rate_haptic": 0.3333333333333333,
    "reversal_rate_passive": 1e-7, "haptic_on_fraction": 0.5, "policy_force_states": 4, "wall_seconds": 3.2})";
  const std::string csv = sweep_following_csv(summary);
  // danger_reduction null and train_penalised_decisions absent (no training): empty fields.
  EXPECT_EQ(csv.substr(csv.find('\n') + 1), "0.25,0.1,,1,3,0,12,1.5,2,0.3333333333333333,1e-07,0.5,4,\n");
}

}  // namespace
}  // namespace satsim::runner
