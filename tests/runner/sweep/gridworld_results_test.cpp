// A gridworld sweep run's results read back from files written here by hand
// (runner/sweep/gridworld_results.h): each row to its algorithm in file order, the derived
// "worlds" column not read, and located errors for rows and cells that do not fit.

#include "runner/sweep/gridworld_results.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <tuple>

#include "core/atomic_file.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_gridworld_results");

const std::string kAlgorithmsHeader = result_header(kAlgorithmColumns) + '\n';
const std::string kWorldsHeader = result_header(kWorldColumns) + '\n';
const std::string kCurveHeader = result_header(kCurveColumns) + '\n';

// A run folder holding these three files (data rows after their headers).
fs::path run_dir(const std::string& algorithms, const std::string& worlds, const std::string& curve) {
  const fs::path dir = kRoot.fresh_for_test();
  fs::create_directories(dir);
  write_file_atomic(dir / "sweep_algorithms.csv", kAlgorithmsHeader + algorithms);
  write_file_atomic(dir / "sweep_worlds.csv", kWorldsHeader + worlds);
  write_file_atomic(dir / "curve.csv", kCurveHeader + curve);
  return dir;
}

// A world's fields in the order of a sweep_worlds.csv row (after its algorithm).
std::tuple<int, int, int, double, double, int> world_row(const WorldResult& w) {
  return {w.world, w.obstacles, w.shortest_path, w.steady_path_length, w.steady_collisions, w.convergence_epoch};
}

TEST(SweepAlgorithmsColumns, TheAlgorithmThenEveryAlgorithmColumnInOrder) {
  ASSERT_EQ(kSweepAlgorithmsColumnCount, 13u);
  EXPECT_EQ(sweep_algorithms_column(0), "algorithm");
  EXPECT_EQ(sweep_algorithms_column(1), "steady_path_length");
  EXPECT_EQ(sweep_algorithms_column(6), "worlds");
  EXPECT_EQ(sweep_algorithms_column(12), "steady_collisions_ci95");
  std::string joined(sweep_algorithms_column(0));
  for (std::size_t i = 1; i < kSweepAlgorithmsColumnCount; ++i) (joined += ',') += sweep_algorithms_column(i);
  EXPECT_EQ(joined + '\n', kAlgorithmsHeader);  // the header sweep_algorithms.csv is written with
  EXPECT_THROW((void)sweep_algorithms_column(13), std::out_of_range);
}

TEST(ReadRunResults, EveryRowGoesToItsAlgorithmInFileOrder) {
  // The "worlds" column (99) is a count derived when written: the worlds come from sweep_worlds.csv.
  const fs::path dir = run_dir("satisficing,12.5,0.25,0.75,150,1,99,4321,2,8,1,1.5,0.125\n"
                               "greedy,40,0,0.05,-1,0,99,18446744073709551615,0,0,0,0,0\n",
                               "greedy,0,3,8,40,0,-1\n"
                               "satisficing,0,3,8,12.5,0.25,150\n"
                               "satisficing,1,4,9,13,0.5,-1\n",
                               "satisficing,100,20.5,1,2,0.5,0.1,0.2,1,1.5\n"
                               "greedy,100,30,3,6,0.25,0.5,1,0,1\n"
                               "satisficing,200,10,0,0,0,0,0,1,1.25\n");
  const std::vector<AlgorithmResult> r = read_run_results(dir);
  ASSERT_EQ(r.size(), 2u);
  const AlgorithmResult &s = r[0], &g = r[1];
  EXPECT_EQ(s.algorithm, learner::Algorithm::Satisficing);
  EXPECT_EQ(s.steady_path_length, 12.5);
  EXPECT_EQ(s.steady_collisions, 0.25);
  EXPECT_EQ(s.steady_reached_fraction, 0.75);
  EXPECT_EQ(s.convergence_epoch_mean, 150);
  EXPECT_EQ(s.worlds_converged, 1);
  EXPECT_EQ(s.env_steps, 4321u);
  EXPECT_EQ(s.capped_epochs, 2u);
  EXPECT_EQ(s.test_trials, 8u);
  EXPECT_EQ(s.capped_test_trials, 1u);
  EXPECT_EQ(s.steady_path_length_ci95, 1.5);
  EXPECT_EQ(s.steady_collisions_ci95, 0.125);
  EXPECT_EQ(g.algorithm, learner::Algorithm::Greedy);
  EXPECT_EQ(g.convergence_epoch_mean, -1);
  EXPECT_EQ(g.env_steps, 18446744073709551615u);  // every digit of the largest count

  ASSERT_EQ(s.worlds.size(), 2u);
  EXPECT_EQ(world_row(s.worlds[1]), std::tuple(1, 4, 9, 13.0, 0.5, -1));
  EXPECT_TRUE(s.worlds[0].curve.empty());  // not in the files
  ASSERT_EQ(g.worlds.size(), 1u);
  EXPECT_EQ(g.worlds[0].steady_path_length, 40);

  ASSERT_EQ(s.curve.size(), 2u);
  EXPECT_EQ(s.curve[0].epoch, 100);
  EXPECT_EQ(s.curve[0].path_length_mean, 20.5);
  EXPECT_EQ(s.curve[0].collisions_ci95, 0.2);
  EXPECT_EQ(s.curve[1].epoch, 200);
  EXPECT_EQ(s.curve[1].exploration_set_mean, 1.25);
  ASSERT_EQ(g.curve.size(), 1u);
  EXPECT_EQ(g.curve[0].path_length_sd, 3);
  EXPECT_EQ(g.curve[0].reached_fraction, 0);
  EXPECT_EQ(s.wall_seconds, 0);  // not in the files either
  EXPECT_TRUE(s.tables.empty());
}

TEST(ReadRunResults, ARowOfAnAlgorithmTheRunDidNotHaveIsLocated) {
  const fs::path dir = run_dir("satisficing,12.5,0.25,0.75,150,1,1,4321,2,8,1,1.5,0.125\n",
                               "satisficing,0,3,8,12.5,0.25,150\n", "satisficing,100,20.5,1,2,0.5,0.1,0.2,1,1.5\n"
                                                                    "softmax,100,30,3,6,0.25,0.5,1,0,1\n");
  EXPECT_EQ(test::input_error_of([&] { read_run_results(dir); }),
            (dir / "curve.csv").string() + ":3: algorithm: algorithm 'softmax' is not in sweep_algorithms.csv");
}

TEST(ReadRunResults, ABadCellIsNamedByItsColumn) {
  // A count cannot be negative.
  const fs::path dir = run_dir("satisficing,12.5,0.25,0.75,150,1,1,-5,2,8,1,1.5,0.125\n", "", "");
  EXPECT_EQ(test::input_error_of([&] { read_run_results(dir); }),
            (dir / "sweep_algorithms.csv").string() + ":2: env_steps: not an integer: '-5'");
}

TEST(ReadRunResults, AMissingFileIsNamed) {
  const fs::path dir = run_dir("", "", "");
  fs::remove(dir / "sweep_worlds.csv");
  const std::string error = test::input_error_of([&] { read_run_results(dir); });
  EXPECT_EQ(error.rfind((dir / "sweep_worlds.csv").string() + ": cannot read file: ", 0), 0u) << error;
}

TEST(CsvAlgorithm, AnUnknownNameIsShownOnOneLineAndCutAt40Characters) {
  CsvRow row;
  row.push_back("Satisficing");  // names are exact, case included
  row.push_back("greedy\nand a second line that goes on and on past forty");
  row.line = 7;
  EXPECT_EQ(test::input_error_of([&] { csv_algorithm(row, 0, "f.csv"); }),
            "f.csv:7: algorithm: unknown algorithm 'Satisficing'");
  EXPECT_EQ(test::input_error_of([&] { csv_algorithm(row, 1, "f.csv"); }),
            "f.csv:7: algorithm: unknown algorithm 'greedy and a second line that goes on an'");
  row[0] = "normalized_boltzmann";
  EXPECT_EQ(csv_algorithm(row, 0, "f.csv"), learner::Algorithm::NormalizedBoltzmann);
}

}  // namespace
}  // namespace satsim::runner
