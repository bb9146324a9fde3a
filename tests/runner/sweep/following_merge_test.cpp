// The car-following sweep's merge (runner/sweep/following_merge.h) on hand-made runs: the
// report's statistics and paired differences by hand, a seed axis, comparisons kept
// within the unpaired axes' values.

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/number_text.h"
#include "runner/mode_dispatch.h"
#include "runner/sweep/following_merge.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_following_merge_test");
fs::path fresh_dir(const std::string& name) { return kRoot.fresh(name); }

// A finished run's folder with a hand-made metrics row: danger_fraction_haptic and
// danger_reduction as given, the others fixed.
void write_hand_run(const fs::path& dir, const SweepRun& r, double haptic, const std::string& reduction) {
  const fs::path d = dir / "runs" / r.id;
  fs::create_directories(d);
  write_file_atomic(d / "sweep_following.csv",
                    "danger_fraction_haptic,danger_fraction_passive,danger_reduction,wilcoxon_p,subjects_better,"
                    "collisions_haptic,collisions_passive,workload_haptic,workload_passive,reversal_rate_haptic,"
                    "reversal_rate_passive,haptic_on_fraction,policy_force_states,train_penalised_decisions\n" +
                        shortest_number(haptic) + ",0.4," + reduction + ",1,1,0,0,1,1,1,1,0.5,7,9\n");
  write_file_atomic(d / "done", "x");
}

// Hand-made runs: one paired axis of two values on three shared seeds.
TEST(FollowingSweepMerge, StatisticsAndPairedDifferencesByHand) {
  const fs::path dir = fresh_dir("hand");
  SweepPlan plan;
  plan.name = "hand";
  plan.mode = kFollowingMode;
  plan.axes = {"learner.gamma"};
  plan.paired = plan.axes;
  plan.seeds = 3;
  const double haptic[2][3] = {{0.1, 0.2, 0.3}, {0.2, 0.4, 0.7}};
  for (std::size_t i = 0; i < 6; ++i) {
    SweepRun r;
    r.index = i;
    r.id = "r000" + std::to_string(i) + "-0000000" + std::to_string(i);
    r.replicate = static_cast<int>(i % 3);
    r.seed = 100 + i % 3;
    r.values = {i < 3 ? "0.95" : "0.5"};
    plan.runs.push_back(r);
    write_hand_run(dir, r, haptic[i / 3][i % 3], i == 4 ? "" : "0.5");  // danger_reduction undefined in one run
  }
  fs::create_directories(dir);
  write_file_atomic(dir / "sweep_plan.toml", plan_toml(plan));
  const SweepTables t = merge_sweep({dir});
  // gamma 0.95: {0.1, 0.2, 0.3}: mean 0.2, sd 0.1, t(0.975, 2) = 4.303 -> ± 4.303 * 0.1 / sqrt(3) = 0.2484.
  EXPECT_NE(t.report_md.find("| 0.95 | danger_fraction_haptic | 3 | 0.2 | 0.1 | -0.04843 … 0.4484 |\n"),
            std::string::npos)
      << t.report_md;
  // A constant metric: sd 0, the interval collapses.
  EXPECT_NE(t.report_md.find("| 0.5 | policy_force_states | 3 | 7 | 0 | 7 … 7 |\n"), std::string::npos);
  // danger_reduction is undefined in one run of gamma 0.5: n = 2.
  EXPECT_NE(t.report_md.find("| 0.5 | danger_reduction | 2 | 0.5 | 0 | 0.5 … 0.5 |\n"), std::string::npos);
  // Δ = {0.1, 0.2, 0.4}: mean 0.2333, sd 0.1528, ± 4.303 * 0.1528 / sqrt(3) = 0.3795. All three positive:
  // W+ = 6, exact two-sided p = 2 / 2^3 = 0.25.
  EXPECT_NE(t.report_md.find("| learner.gamma 0.95 → 0.5 | danger_fraction_haptic | 3 | 0.2333 | 0.1528 | "
                             "-0.1462 … 0.6128 | 0.25 |\n"),
            std::string::npos)
      << t.report_md;
  // No difference at all: p = 1.
  EXPECT_NE(t.report_md.find("| learner.gamma 0.95 → 0.5 | danger_fraction_passive | 3 | 0 | 0 | 0 … 0 | 1 |\n"),
            std::string::npos);
  // Only the two seeds where both runs define danger_reduction are compared.
  EXPECT_NE(t.report_md.find("| learner.gamma 0.95 → 0.5 | danger_reduction | 2 |"), std::string::npos);
  const std::size_t row1 = t.results_csv.find('\n') + 1;
  EXPECT_EQ(t.results_csv.substr(row1, t.results_csv.find('\n', row1) + 1 - row1),
            "0,r0000-00000000,0,100,0.95,0.1,0.4,0.5,1,1,0,0,1,1,1,1,0.5,7,9\n");
  EXPECT_NE(t.results_csv.find("\n4,r0004-00000004,1,101,0.5,0.4,0.4,,1,1,"), std::string::npos);  // undefined: empty
}

// A seed axis: the run's seed column is the axis, written once.
TEST(FollowingSweepMerge, ASeedAxisIsTheSeedColumnOnly) {
  const fs::path dir = fresh_dir("seed_axis");
  SweepPlan plan;
  plan.name = "seed axis";
  plan.mode = kFollowingMode;
  plan.axes = {"seed", "learner.gamma"};
  plan.paired = {"learner.gamma"};
  for (std::size_t i = 0; i < 2; ++i) {
    SweepRun r;
    r.index = i;
    r.id = "r000" + std::to_string(i) + "-0000000" + std::to_string(i);
    r.seed = 1 + i;
    r.values = {std::to_string(1 + i), "0.95"};
    plan.runs.push_back(r);
    write_hand_run(dir, r, 0.1, "0.5");
  }
  fs::create_directories(dir);
  write_file_atomic(dir / "sweep_plan.toml", plan_toml(plan));
  const SweepTables t = merge_sweep({dir});
  EXPECT_EQ(t.results_csv.rfind("index,id,replicate,seed,learner.gamma,danger_fraction_haptic,", 0), 0u)
      << t.results_csv;
  EXPECT_NE(t.results_csv.find("\n1,r0001-00000001,0,2,0.95,0.1,"), std::string::npos) << t.results_csv;
}

// Hand-made runs: an unpaired axis (gamma) makes groups; the paired one (forces) is
// compared within each group only, on that group's seeds.
TEST(FollowingSweepMerge, ComparisonsStayWithinTheUnpairedAxesValues) {
  const fs::path dir = fresh_dir("groups");
  SweepPlan plan;
  plan.name = "groups";
  plan.mode = kFollowingMode;
  plan.axes = {"learner.gamma", "pedal.haptic_forces_N"};
  plan.paired = {"pedal.haptic_forces_N"};
  plan.seeds = 2;
  // gamma 0.95: forces A {0.1, 0.3}, B {0.2, 0.6}; gamma 0.5: all 0.5.
  const double haptic[8] = {0.1, 0.3, 0.2, 0.6, 0.5, 0.5, 0.5, 0.5};
  for (std::size_t i = 0; i < 8; ++i) {
    SweepRun r;
    r.index = i;
    r.id = "r000" + std::to_string(i) + "-0000000" + std::to_string(i);
    r.replicate = static_cast<int>(i % 2);
    r.seed = (i < 4 ? 10 : 20) + i % 2;  // each gamma has its own seeds
    r.values = {i < 4 ? "0.95" : "0.5", (i / 2) % 2 == 0 ? "[0, 10, 25]" : "[0, 5, 10]"};
    plan.runs.push_back(r);
    write_hand_run(dir, r, haptic[i], "0.5");
  }
  write_file_atomic(dir / "sweep_plan.toml", plan_toml(plan));
  const SweepTables t = merge_sweep({dir});
  // Δ {0.1, 0.3}: mean 0.2, sd 0.1414, t(0.975, 1) = 12.71 -> ± 12.71 * 0.1414 / sqrt(2) = 1.271; both
  // positive: exact p = 2 / 2^2 = 0.5.
  EXPECT_NE(t.report_md.find("| 0.95 | pedal.haptic_forces_N [0, 10, 25] → [0, 5, 10] | danger_fraction_haptic | 2 | "
                             "0.2 | 0.1414 | -1.071 … 1.471 | 0.5 |\n"),
            std::string::npos)
      << t.report_md;
  EXPECT_NE(t.report_md.find("| 0.5 | pedal.haptic_forces_N [0, 10, 25] → [0, 5, 10] | danger_fraction_haptic | 2 | "
                             "0 | 0 | 0 … 0 | 1 |\n"),
            std::string::npos);
  EXPECT_EQ(t.report_md.find("learner.gamma 0.95 → 0.5"), std::string::npos);  // groups are not compared
  // Per configuration: four of them, gamma and forces both shown.
  EXPECT_NE(t.report_md.find("| 0.95 | [0, 5, 10] | danger_fraction_haptic | 2 | 0.4 | 0.2828 |"), std::string::npos);
}

}  // namespace
}  // namespace satsim::runner
