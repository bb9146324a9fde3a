// Sweep expansion: run order, ids, derived seeds, shards and the plan file.

#include <gtest/gtest.h>

#include <limits>

#include "core/atomic_file.h"
#include "core/rng.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {
namespace {

const std::string kDir = std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps";

SweepPlan tiny_plan() { return expand_sweep(read_sweep_file(kDir + "/tiny.toml")); }

TEST(SweepPlan, RowMajorOrderWithTheReplicateInnermost) {
  const SweepPlan p = tiny_plan();
  ASSERT_EQ(p.runs.size(), 16u);  // 2 rc x 2 densities x 2 algorithm arms x 2 seeds
  EXPECT_EQ(p.axes, (std::vector<std::string>{"world.rc", "world.random.obstacles", "learner.algorithms"}));
  const std::vector<std::string> first = {"0.6", "2", "[\"satisficing\"]"};
  EXPECT_EQ(p.runs[0].values, first);
  EXPECT_EQ(p.runs[1].values, first);
  EXPECT_EQ(p.runs[0].replicate, 0);
  EXPECT_EQ(p.runs[1].replicate, 1);
  EXPECT_EQ(p.runs[2].values, (std::vector<std::string>{"0.6", "2", "[\"softmax\"]"}));
  EXPECT_EQ(p.runs[4].values, (std::vector<std::string>{"0.6", "6", "[\"satisficing\"]"}));
  EXPECT_EQ(p.runs[8].values, (std::vector<std::string>{"0.99", "2", "[\"satisficing\"]"}));
  EXPECT_EQ(p.runs[15].values, (std::vector<std::string>{"0.99", "6", "[\"softmax\"]"}));
  for (std::size_t i = 0; i < p.runs.size(); ++i) EXPECT_EQ(p.runs[i].index, i);
}

TEST(SweepPlan, IdsNameIndexAndOverrides) {
  const SweepPlan p = tiny_plan();
  // Golden: outputs of earlier sweeps live under these names, so they must not change.
  EXPECT_EQ(p.runs[0].id, "r0000-1eaae198");
  EXPECT_EQ(p.runs[15].id, "r0015-5ade448a");
  std::string canonical;
  for (const auto& o : p.runs[3].overrides) canonical += o.key_path + "=" + o.value_text + "\n";
  EXPECT_EQ(p.runs[3].id, "r0003-" + hex64(fnv1a64(canonical)).substr(0, 8));
  // [set] first (9 keys), then the axes, then the seed.
  ASSERT_EQ(p.runs[3].overrides.size(), 13u);
  EXPECT_EQ(p.runs[3].overrides[0].key_path, "world.random.width");
  EXPECT_EQ(p.runs[3].overrides[9].key_path, "world.rc");
  EXPECT_EQ(p.runs[3].overrides[12].key_path, "seed");
  EXPECT_EQ(p.runs[3].overrides[12].value_text, std::to_string(p.runs[3].seed));
}

TEST(SweepPlan, DerivedSeedsAreStableAndSharedAcrossPairedAxes) {
  const SweepPlan p = tiny_plan();
  EXPECT_EQ(p.runs[0].seed, 6843246662628007324ull);
  EXPECT_EQ(p.runs[1].seed, 2300494174052298668ull);
  // The documented rule, from the base seed 4300 and the unpaired coordinates.
  const std::uint64_t mask = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(p.runs[1].seed, derive_seed(4300 ^ fnv1a64("world.rc=0.6\nworld.random.obstacles=2\n"), 1) & mask);
  EXPECT_EQ(p.runs[2].seed, p.runs[0].seed);  // softmax meets satisficing's worlds and seeds
  EXPECT_EQ(p.runs[3].seed, p.runs[1].seed);
  EXPECT_NE(p.runs[4].seed, p.runs[0].seed);  // another density: other worlds
  EXPECT_EQ(expand_sweep(read_sweep_file(kDir + "/tiny.toml")).runs[9].seed, p.runs[9].seed);
}

TEST(SweepPlan, ShardsPartitionTheRuns) {
  const SweepPlan p = tiny_plan();
  std::vector<int> owners(p.runs.size(), 0);
  for (std::size_t i = 0; i < 3; ++i) {
    const Shard s = parse_shard(std::to_string(i) + "/3");
    for (const auto& r : p.runs) owners[r.index] += s.contains(r.index) ? 1 : 0;
  }
  for (int n : owners) EXPECT_EQ(n, 1);
  const Shard s = parse_shard("1/3");
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(3));
  for (const char* bad : {"3/3", "1", "a/3", "1/0", "-1/3", "1/3x"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "<command line>: --shard: expected I/N with 0 <= I < N, got '" +
                                           std::string(bad) + "'");
    }
  }
}

TEST(SweepPlan, EveryRunIsValidatedAgainstTheBaseBeforeRunning) {
  const std::string text =
      "base = \"../paper/section4_3.toml\"\n[axes]\n\"learner.gamma\" = [0.9, 2.0]\n\"learner.gama\" = [1]\n";
  const SweepSpec spec = read_sweep_text(text, "s.toml", kDir);
  const SweepPlan plan = expand_sweep(spec);
  try {
    load_gridworld_sweep_scenarios(spec, plan);
    ADD_FAILURE();
  } catch (const InputError& e) {
    // Located at the axis value in the sweep file, naming the run.
    EXPECT_EQ(std::string(e.what()), "s.toml:4:19: learner.gama: unknown key (did you mean 'gamma'?) (run " + plan.runs[0].id + ")");
  }
  const SweepSpec spec2 = read_sweep_text(
      "base = \"../paper/section4_3.toml\"\n[axes]\n\"learner.gamma\" = [0.9, 2.0]\n", "s.toml", kDir);
  try {
    load_gridworld_sweep_scenarios(spec2, expand_sweep(spec2));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 52), "s.toml:3:25: learner.gamma: must be in [0, 1], got 2");
  }
  const SweepSpec spec3 = read_sweep_text(
      "base = \"../paper/section4_3.toml\"\nseeds = 2\n[set]\n\"experiment.learners\" = 0\n", "s.toml", kDir);
  try {
    expand_sweep(spec3);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.toml:4:25: experiment.learners: must be in [1, 1000000], got 0");
  }
}

TEST(SweepPlan, PlanFileRoundTrips) {
  const SweepPlan p = tiny_plan();
  const SweepPlan q = read_plan_toml(plan_toml(p), "sweep_plan.toml");
  EXPECT_EQ(q.name, "tiny");
  EXPECT_EQ(q.axes, p.axes);
  EXPECT_EQ(q.paired, p.paired);
  EXPECT_EQ(q.seeds, 2);
  ASSERT_EQ(q.runs.size(), p.runs.size());
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    EXPECT_EQ(q.runs[i].id, p.runs[i].id);
    EXPECT_EQ(q.runs[i].seed, p.runs[i].seed);
    EXPECT_EQ(q.runs[i].replicate, p.runs[i].replicate);
    EXPECT_EQ(q.runs[i].values, p.runs[i].values);
  }
  EXPECT_EQ(plan_toml(q), plan_toml(p));
}

TEST(SweepPlan, ShippedSweepsExpandAndValidate) {
  const SweepSpec s43 = read_sweep_file(kDir + "/section4_3.toml");
  const SweepPlan p43 = expand_sweep(s43);
  ASSERT_EQ(p43.runs.size(), 14u);  // 2 slip levels x 7 densities
  EXPECT_EQ(p43.runs[13].values, (std::vector<std::string>{"0.99", "65"}));
  const auto scenarios = load_gridworld_sweep_scenarios(s43, p43);
  EXPECT_EQ(scenarios[13].random.obstacles, 65);
  EXPECT_EQ(scenarios[13].algorithms.size(), 3u);
  EXPECT_EQ(scenarios[13].seed, p43.runs[13].seed);
  // A seed axis is used as given: the bench's own seed, nothing derived.
  const SweepSpec b42 = read_sweep_file(kDir + "/bench_paper_4_2.toml");
  const SweepPlan p42 = expand_sweep(b42);
  ASSERT_EQ(p42.runs.size(), 12u);  // 3 slip levels x 4 algorithms, one run each
  for (const auto& r : p42.runs) {
    EXPECT_EQ(r.seed, 4200u);
    EXPECT_EQ(r.overrides.back().key_path, "learner.algorithms");
  }
  const auto s42 = load_gridworld_sweep_scenarios(b42, p42);
  EXPECT_EQ(s42[11].rc, 0.99);
  EXPECT_EQ(s42[11].algorithms, std::vector<learner::Algorithm>{learner::Algorithm::NormalizedSoftmax});
  const std::pair<const char*, std::size_t> others[] = {{"/bench.toml", 16}, {"/bench_paper_4_3.toml", 28}};
  for (const auto& [f, runs] : others) {
    const SweepSpec s = read_sweep_file(kDir + f);
    EXPECT_EQ(load_gridworld_sweep_scenarios(s, expand_sweep(s)).size(), runs) << f;
  }
}

TEST(SweepPlan, ReportHeadingNamesTheRunsAxesSeedsAndPairedAxes) {
  SweepPlan p;
  p.name = "demo";
  p.runs.resize(3);
  EXPECT_EQ(sweep_report_heading(p, "runs", "shared seeds"), "# Sweep: demo\n\n3 runs; 1 seed per configuration");
  p.axes = {"world.rc", "learner.algorithms"};
  p.paired = {"learner.algorithms"};
  p.seeds = 2;
  EXPECT_EQ(sweep_report_heading(p, "car-following runs", "shared seeds"),
            "# Sweep: demo\n\n3 car-following runs over `world.rc`, `learner.algorithms`; 2 seeds per configuration; "
            "paired axes (shared seeds): `learner.algorithms`");
}

}  // namespace
}  // namespace satsim::runner
