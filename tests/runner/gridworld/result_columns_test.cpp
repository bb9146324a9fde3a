// The gridworld result files' columns (runner/gridworld/result_columns.h): the header and
// a row of each file written by hand, and a value read back equal to the one written.

#include <gtest/gtest.h>

#include "runner/gridworld/outputs.h"
#include "runner/gridworld/result_columns.h"

namespace satsim::runner {
namespace {

TEST(ResultColumns, HeadersNameEveryColumnAfterTheAlgorithm) {
  EXPECT_EQ(result_header(kCurveColumns),
            "algorithm,epoch,path_length_mean,path_length_sd,path_length_ci95,collisions_mean,collisions_sd,"
            "collisions_ci95,reached_fraction,exploration_set_mean");
  EXPECT_EQ(result_header(kWorldColumns),
            "algorithm,world,obstacles,shortest_path,steady_path_length,steady_collisions,convergence_epoch");
  EXPECT_EQ(result_header(kAlgorithmColumns),
            "algorithm,steady_path_length,steady_collisions,steady_reached_fraction,convergence_epoch_mean,"
            "worlds_converged,worlds,env_steps,capped_epochs,test_trials,capped_test_trials,"
            "steady_path_length_ci95,steady_collisions_ci95");
}

TEST(ResultColumns, RowsAreShortestNumbersAndDecimalIntegers) {
  CurvePoint c;
  c.epoch = 300;
  c.path_length_mean = 41.25;
  c.path_length_sd = 0.1;  // not exactly representable: its shortest text is still "0.1"
  c.collisions_ci95 = 1.0 / 3.0;
  c.reached_fraction = 1;
  std::string row;
  append_result_row(row, "softmax", c, kCurveColumns);
  EXPECT_EQ(row, "softmax,300,41.25,0.1,0,0,0,0.3333333333333333,1,0\n");

  AlgorithmResult r;
  r.algorithm = learner::Algorithm::Greedy;
  r.steady_path_length = 1e6;  // to_chars picks the shorter form: "1e+06"
  r.convergence_epoch_mean = -1;
  r.worlds_converged = 0;
  r.worlds.resize(10);  // the derived "worlds" column counts them
  r.env_steps = 18446744073709551615u;  // the largest count: every digit kept
  r.capped_test_trials = 7;
  row.clear();
  append_result_row(row, "greedy", r, kAlgorithmColumns);
  EXPECT_EQ(row, "greedy,1e+06,0,0,-1,0,10,18446744073709551615,0,0,7,0,0\n");
}

TEST(ResultColumns, WorldsCsvIsOneRowPerAlgorithmAndWorld) {
  AlgorithmResult a;
  a.algorithm = learner::Algorithm::Satisficing;
  a.worlds.push_back({0, 12, 30, {}, 35.5, 0.25, 2600});
  a.worlds.push_back({1, 9, 28, {}, 31, 0, -1});
  EXPECT_EQ(worlds_csv({a}),
            "algorithm,world,obstacles,shortest_path,steady_path_length,steady_collisions,convergence_epoch\n"
            "satisficing,0,12,30,35.5,0.25,2600\n"
            "satisficing,1,9,28,31,0,-1\n");
}

}  // namespace
}  // namespace satsim::runner
