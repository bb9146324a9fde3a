// The gridworld sweep's merge (runner/sweep/gridworld_merge.h) on hand-made runs: rows and
// configurations in plan order, the per-configuration statistics and paired differences by
// hand, a seed axis, comparisons kept within the unpaired axes' values, located bad cells.

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/number_text.h"
#include "runner/gridworld/result_columns.h"
#include "runner/sweep/gridworld_merge.h"
#include "runner/sweep/gridworld_results.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_gridworld_merge_test");
fs::path fresh_dir(const std::string& name) { return kRoot.fresh(name); }

const std::string kWorldsHeader =
    "algorithm,world,obstacles,shortest_path,steady_path_length,steady_collisions,convergence_epoch\n";

// A sweep_algorithms.csv row: `algorithm` with the steady reached fraction as given, the
// other eleven cells fixed (path 10, collisions 1, ..., collisions ci95 0.5).
std::string algorithm_row(const std::string& algorithm, const std::string& reached) {
  return algorithm + ",10,1," + reached + ",100,2,2,500,0,20,0,1,0.5\n";
}

// A world row: world index, then steady path length, collisions and convergence epoch
// (obstacles 5 and shortest path 9 fixed).
std::string world_row(const std::string& algorithm, int world, double path, double collisions, int convergence) {
  return algorithm + "," + std::to_string(world) + ",5,9," + shortest_number(path) + "," + shortest_number(collisions) +
         "," + std::to_string(convergence) + "\n";
}

// A finished run's folder `dir`/runs/<id> holding the two files the merge reads.
fs::path write_run(const fs::path& dir, const SweepRun& r, const std::string& algorithm_rows,
                   const std::string& world_rows) {
  const fs::path d = dir / "runs" / r.id;
  fs::create_directories(d);
  write_file_atomic(d / "sweep_algorithms.csv", result_header(kAlgorithmColumns) + "\n" + algorithm_rows);
  write_file_atomic(d / "sweep_worlds.csv", kWorldsHeader + world_rows);
  write_file_atomic(d / "done", "x");
  return d;
}

SweepRun run(std::size_t index, std::uint64_t seed, std::vector<std::string> values) {
  SweepRun r;
  r.index = index;
  r.id = "r000" + std::to_string(index) + "-0000000" + std::to_string(index);
  r.seed = seed;
  r.values = std::move(values);
  return r;
}

// The line of `text` that starts with `prefix`, or "" (for a failure message that shows it).
std::string line_starting(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find("\n" + prefix);
  if (at == std::string::npos) return "";
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

// Runs in two shard folders, given as finished_run_dirs gives them (by run index): the
// rows follow the plan, not the folders, and configurations keep the plan's order (not sorted).
TEST(GridworldMerge, RowsComeInRunOrderWhateverTheFolderOrder) {
  const fs::path a = fresh_dir("order_a"), b = fresh_dir("order_b");
  SweepPlan plan;
  plan.name = "order";
  plan.axes = {"world.rc"};
  plan.runs = {run(0, 30, {"0.99"}), run(1, 10, {"0.6"}), run(2, 20, {"0.9"})};
  std::vector<fs::path> dirs(3);
  dirs[2] = write_run(a, plan.runs[2], algorithm_row("satisficing", "1"), world_row("satisficing", 0, 10, 0, 50));
  dirs[0] = write_run(b, plan.runs[0], algorithm_row("softmax", "1") + algorithm_row("satisficing", "1"),
                      world_row("softmax", 0, 30, 0, 50) + world_row("satisficing", 0, 10, 0, 50));
  dirs[1] = write_run(b, plan.runs[1], algorithm_row("satisficing", "1"), world_row("satisficing", 0, 20, 0, 50));
  const SweepTables t = merge_gridworld_sweep(plan, dirs);
  // A row per run and algorithm, the run's two algorithms in its file's order; index, id, replicate, seed, rc.
  const std::string rest = ",10,1,1,100,2,2,500,0,20,0,1,0.5\n";
  EXPECT_EQ(t.results_csv.substr(t.results_csv.find('\n') + 1),
            "0,r0000-00000000,0,30,0.99,softmax" + rest + "0,r0000-00000000,0,30,0.99,satisficing" + rest +
                "1,r0001-00000001,0,10,0.6,satisficing" + rest + "2,r0002-00000002,0,20,0.9,satisficing" + rest);
  // Per configuration: 0.99 (softmax then satisficing, as first seen), 0.6, 0.9.
  const std::size_t soft = t.report_md.find("| 0.99 | softmax | 1 | 30 |"),
                    sat = t.report_md.find("| 0.99 | satisficing | 1 | 10 |"),
                    rc06 = t.report_md.find("| 0.6 | satisficing | 1 | 20 |"),
                    rc09 = t.report_md.find("| 0.9 | satisficing | 1 | 10 |");
  ASSERT_NE(rc09, std::string::npos) << t.report_md;
  EXPECT_LT(soft, sat);
  EXPECT_LT(sat, rc06);
  EXPECT_LT(rc06, rc09);
  // Only rc 0.99 has two arms (the two algorithms of run 0, on its seed and world 0): satisficing against the
  // first seen, softmax. Δ path 10 - 30 = -20; collisions and convergence equal.
  EXPECT_EQ(line_starting(t.report_md, "| 0.99 | satisficing − "),
            "| 0.99 | satisficing − softmax | 1 | 0 | 0 | 0 … 0 | 0 | 0 | 0 … 0 | 1 | -20 | -20 … -20 |")
      << t.report_md;
  EXPECT_EQ(t.report_md.find(" − satisficing |"), std::string::npos);  // no other comparison
  EXPECT_EQ(t.report_md.rfind("# Sweep: order\n\n3 runs over `world.rc`; 1 seed per configuration.\n\n", 0), 0u)
      << t.report_md.substr(0, 200);
}

// Two seeds of one configuration as a seed axis: the seed is the seed column only (not a
// second one, not a configuration column), and the two runs' worlds pool into four units.
TEST(GridworldMerge, ASeedAxisPoolsItsRunsIntoOneConfiguration) {
  const fs::path dir = fresh_dir("seed_axis");
  SweepPlan plan;
  plan.name = "seeds";
  plan.axes = {"seed", "world.rc"};
  plan.runs = {run(0, 1, {"1", "0.6"}), run(1, 2, {"2", "0.6"})};
  const std::vector<fs::path> dirs = {
      write_run(dir, plan.runs[0], algorithm_row("satisficing", "0.4"),
                world_row("satisficing", 0, 10, 1, 100) + world_row("satisficing", 1, 14, 1, -1)),
      write_run(dir, plan.runs[1], algorithm_row("satisficing", "0.5"),
                world_row("satisficing", 0, 12, 1, 300) + world_row("satisficing", 1, 16, 1, -1))};
  const SweepTables t = merge_gridworld_sweep(plan, dirs);
  EXPECT_EQ(t.results_csv.substr(0, t.results_csv.find('\n')),
            "index,id,replicate,seed,world.rc," + result_header(kAlgorithmColumns));
  EXPECT_NE(t.results_csv.find("\n1,r0001-00000001,0,2,0.6,satisficing,10,1,0.5,"), std::string::npos)
      << t.results_csv;
  EXPECT_NE(t.report_md.find("\n| world.rc | algorithm | n | path length |"), std::string::npos) << t.report_md;
  // Path {10, 14, 12, 16}: mean 13, sd sqrt(20 / 3) = 2.582, t(0.975, 3) = 3.182 -> ± 3.182 * 2.582 / 2 = 4.108.
  // Collisions all 1. Convergence over the 2 units that converged, {100, 300}: mean 200, sd 141.4,
  // t(0.975, 1) = 12.706 -> ± 12.706 * 141.4 / sqrt(2) = 1270.6. Reached: mean of {0.4, 0.5} = 0.45 < 0.5: no goal.
  EXPECT_EQ(line_starting(t.report_md, "| 0.6 | satisficing |"),
            "| 0.6 | satisficing | 4 | 13 | 2.582 | 8.892 … 17.11 | 1 | 0 | 1 … 1 | 200 | 141.4 | -1071 … 1471 | 2 | "
            "0.45 | no goal |")
      << t.report_md;
  EXPECT_NE(t.report_md.find("None: no configuration has two arms"), std::string::npos);  // one arm only
  // A figure for each axis but the seed.
  EXPECT_EQ(t.figures.size(), 1u);
  EXPECT_TRUE(t.figures.count("pictures/by_world_rc.png"));
}

// The verdict: "goal" from a reached fraction of 0.5 (at least the threshold) once an arm
// converged; no convergence means "never" and no verdict, whatever the reached fraction.
TEST(GridworldMerge, AnArmThatNeverConvergedHasNoVerdict) {
  const fs::path dir = fresh_dir("verdict");
  SweepPlan plan;
  plan.name = "verdict";
  plan.axes = {"world.rc"};
  plan.seeds = 2;
  plan.runs = {run(0, 1, {"0.6"}), run(1, 2, {"0.9"})};
  const std::vector<fs::path> dirs = {
      write_run(dir, plan.runs[0], algorithm_row("satisficing", "0.9"),
                world_row("satisficing", 0, 10, 0, -1) + world_row("satisficing", 1, 10, 0, -1)),
      write_run(dir, plan.runs[1], algorithm_row("satisficing", "0.5"),
                world_row("satisficing", 0, 10, 0, 100) + world_row("satisficing", 1, 10, 0, 200))};
  const SweepTables t = merge_gridworld_sweep(plan, dirs);
  EXPECT_NE(t.report_md.find("; 2 seeds per configuration."), std::string::npos) << t.report_md.substr(0, 200);
  EXPECT_EQ(line_starting(t.report_md, "| 0.6 |"),
            "| 0.6 | satisficing | 2 | 10 | 0 | 10 … 10 | 0 | 0 | 0 … 0 | never | – | – | 0 | 0.9 | – |")
      << t.report_md;
  // Convergence {100, 200}: mean 150, sd 70.71, ± 12.706 * 70.71 / sqrt(2) = 635.3.
  EXPECT_EQ(line_starting(t.report_md, "| 0.9 |"),
            "| 0.9 | satisficing | 2 | 10 | 0 | 10 … 10 | 0 | 0 | 0 … 0 | 150 | 70.71 | -485.3 … 785.3 | 2 | 0.5 | "
            "goal |")
      << t.report_md;
}

// A paired axis that is not the algorithm's: arms are labelled by its value, and only the
// units that share seed and world are compared (world 2 of the second run has no partner).
TEST(GridworldMerge, PairedArmsCompareOnlyUnitsThatShareSeedAndWorld) {
  const fs::path dir = fresh_dir("paired");
  SweepPlan plan;
  plan.name = "paired";
  plan.axes = {"world.rc"};
  plan.paired = {"world.rc"};
  plan.runs = {run(0, 5, {"0.6"}), run(1, 5, {"0.9"})};
  const std::vector<fs::path> dirs = {
      write_run(dir, plan.runs[0], algorithm_row("satisficing", "1"),
                world_row("satisficing", 0, 10, 2, 100) + world_row("satisficing", 1, 20, 2, -1)),
      write_run(dir, plan.runs[1], algorithm_row("satisficing", "1"),
                world_row("satisficing", 0, 14, 1, 80) + world_row("satisficing", 1, 22, 3, 50) +
                    world_row("satisficing", 2, 99, 9, 10))};
  const SweepTables t = merge_gridworld_sweep(plan, dirs);
  EXPECT_NE(t.report_md.find("; paired axes (shared worlds and seeds): `world.rc`.\n"), std::string::npos);
  // Worlds 0 and 1: Δ collisions {-1, 1}: mean 0, sd 1.414, ± 12.706 * 1.414 / sqrt(2) = 12.71. Δ convergence only
  // on world 0, where both converged: {-20}, n 1, sd 0. Δ path {4, 2}: mean 3, ± 12.706 -> -9.706 … 15.71.
  EXPECT_EQ(line_starting(t.report_md, "| satisficing, world.rc = 0.9 − "),
            "| satisficing, world.rc = 0.9 − satisficing, world.rc = 0.6 | 2 | 0 | 1.414 | -12.71 … 12.71 | -20 | 0 | "
            "-20 … -20 | 1 | 3 | -9.706 … 15.71 |")
      << t.report_md;
  // Per configuration all three of the second run's worlds count: path {14, 22, 99}.
  EXPECT_NE(t.report_md.find("| 0.9 | satisficing | 3 | 45 |"), std::string::npos) << t.report_md;
}

// An unpaired axis (rc) makes groups with their own seeds; the algorithm arms are compared
// within each group only, and an algorithm axis adds nothing to the arm's label.
TEST(GridworldMerge, ComparisonsStayWithinTheUnpairedAxesValues) {
  const fs::path dir = fresh_dir("groups");
  SweepPlan plan;
  plan.name = "groups";
  plan.axes = {"world.rc", "learner.algorithms"};
  plan.paired = {"learner.algorithms"};
  plan.runs = {run(0, 1, {"0.6", "[\"satisficing\"]"}), run(1, 1, {"0.6", "[\"softmax\"]"}),
               run(2, 2, {"0.9", "[\"satisficing\"]"}), run(3, 2, {"0.9", "[\"softmax\"]"})};
  const std::vector<fs::path> dirs = {
      write_run(dir, plan.runs[0], algorithm_row("satisficing", "1"), world_row("satisficing", 0, 10, 2, 100)),
      write_run(dir, plan.runs[1], algorithm_row("softmax", "1"), world_row("softmax", 0, 16, 1, 150)),
      write_run(dir, plan.runs[2], algorithm_row("satisficing", "1"), world_row("satisficing", 0, 20, 0, -1)),
      write_run(dir, plan.runs[3], algorithm_row("softmax", "1"), world_row("softmax", 0, 20, 0, -1))};
  const SweepTables t = merge_gridworld_sweep(plan, dirs);
  EXPECT_EQ(t.report_md.rfind("# Sweep: groups\n\n4 runs over `world.rc`, `learner.algorithms`; 1 seed per "
                              "configuration; paired axes (shared worlds and seeds): `learner.algorithms`.\n\n",
                              0),
            0u)
      << t.report_md.substr(0, 300);
  EXPECT_NE(t.report_md.find("\n| world.rc | difference | n |"), std::string::npos) << t.report_md;
  // rc 0.6, one unit: Δ collisions -1, Δ convergence 150 - 100 = 50, Δ path 6, each with sd 0.
  EXPECT_EQ(line_starting(t.report_md, "| 0.6 | softmax − "),
            "| 0.6 | softmax − satisficing | 1 | -1 | 0 | -1 … -1 | 50 | 0 | 50 … 50 | 1 | 6 | 6 … 6 |")
      << t.report_md;
  // rc 0.9: neither converged, so no convergence difference.
  EXPECT_EQ(line_starting(t.report_md, "| 0.9 | softmax − "),
            "| 0.9 | softmax − satisficing | 1 | 0 | 0 | 0 … 0 | – | – | – | 0 | 0 | 0 … 0 |")
      << t.report_md;
  EXPECT_EQ(t.report_md.find("learner.algorithms = "), std::string::npos);
}

// Every cell is checked before it is copied; a bad one is located at its file, line and column.
TEST(GridworldMerge, BadCellsAreLocatedAtTheirFileLineAndColumn) {
  const fs::path dir = fresh_dir("bad");
  SweepPlan plan;
  plan.name = "bad";
  plan.runs = {run(0, 1, {})};
  const std::string world = world_row("satisficing", 0, 10, 0, 100);
  fs::path d = write_run(dir, plan.runs[0], algorithm_row("satisficing", "nan"), world);
  EXPECT_EQ(test::input_error_of([&] { merge_gridworld_sweep(plan, {d}); }),
            (d / "sweep_algorithms.csv").string() + ":2: steady_reached_fraction: not a finite number: 'nan'");
  d = write_run(dir, plan.runs[0], algorithm_row("satisficing", "1"), world + "sarsa,1,5,9,10,0,100\n");
  EXPECT_EQ(test::input_error_of([&] { merge_gridworld_sweep(plan, {d}); }),
            (d / "sweep_worlds.csv").string() + ":3: algorithm: unknown algorithm 'sarsa'");
  d = write_run(dir, plan.runs[0], algorithm_row("satisficing", "1"), "satisficing,0.5,5,9,10,0,100\n");
  EXPECT_EQ(test::input_error_of([&] { merge_gridworld_sweep(plan, {d}); }),
            (d / "sweep_worlds.csv").string() + ":2: world: not an integer: '0.5'");
}

// The summary cells go into results.csv as the run wrote them, not reformatted.
TEST(GridworldMerge, ResultCellsAreCopiedAsWritten) {
  const fs::path dir = fresh_dir("as_written");
  SweepPlan plan;
  plan.name = "as written";
  plan.runs = {run(0, 1, {})};
  const fs::path d = write_run(dir, plan.runs[0], "\"satisficing\",10.50,1,1.0,100,2,2,500,0,20,0,1,0.5\n",
                               world_row("satisficing", 0, 10, 0, 100));
  const SweepTables t = merge_gridworld_sweep(plan, {d});
  EXPECT_EQ(t.results_csv.substr(t.results_csv.find('\n') + 1),
            "0,r0000-00000000,0,1,satisficing,10.50,1,1.0,100,2,2,500,0,20,0,1,0.5\n");
}

}  // namespace
}  // namespace satsim::runner
