#include "runner/stats/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace satsim::runner {
namespace {

TEST(Summarize, HandComputedSample) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, sum of squares 32, sample sd sqrt(32/7).
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  const SampleSummary s = summarize(v);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7.0));
  EXPECT_NEAR(s.ci95, 2.365 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-12);  // t(0.975, 7) = 2.365
}

TEST(Summarize, EmptyAndSingleton) {
  EXPECT_EQ(summarize(std::vector<double>{}).n, 0u);
  const SampleSummary one = summarize(std::vector<double>{3.0});
  EXPECT_EQ(one.mean, 3.0);
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_EQ(one.ci95, 0.0);
}

TEST(StudentT, TableAndLargeSampleExpansion) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(30), 2.042);
  EXPECT_NEAR(student_t_975(60), 2.000, 1e-3);    // tabulated 2.0003
  EXPECT_NEAR(student_t_975(120), 1.980, 1e-3);   // tabulated 1.9799
  EXPECT_NEAR(student_t_975(100000), 1.960, 1e-3);
}

TEST(SteadyState, MeanOfTheLastPoints) {
  const std::vector<double> c{100, 50, 10, 2, 4, 6};
  EXPECT_DOUBLE_EQ(steady_state(c, 3), 4.0);
  EXPECT_DOUBLE_EQ(steady_state(c, 100), 172.0 / 6.0);  // fewer points than asked: all of them
}

TEST(ConvergenceIndex, FirstRunningMeanWithinToleranceOfBothCurves) {
  // Path converges at index 4 (mean of 30,12,10,10,10 = 14.4 > 12; index 5: 10,10,10,10,10? no).
  const std::vector<double> path{100, 30, 12, 10, 10, 10, 10, 10, 10};
  const std::vector<double> coll{5, 1, 1, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2};
  const std::vector<double> steady{10, 0.2};
  const std::span<const double> curves[2] = {path, coll};
  // Running means of 5 ending at i = 4: path 32.4, coll 1.48; i = 5: path 14.4, coll 0.52;
  // i = 6: path 10.4 (within 20 %), coll 0.36 (80 % off); i = 7: path 10, coll 0.2 -> converged.
  EXPECT_EQ(convergence_index(curves, steady, 5, 0.2), std::optional<std::size_t>(7));
  // With 100 % tolerance i = 6 is close enough for both (10.4 vs 10, 0.36 vs 0.2).
  EXPECT_EQ(convergence_index(curves, steady, 5, 1.0), std::optional<std::size_t>(6));
  const std::vector<double> never{1, 2, 3, 4, 5, 6};
  const std::span<const double> one[1] = {never};
  const std::vector<double> s1{100};
  EXPECT_EQ(convergence_index(one, s1, 5, 0.2), std::nullopt);
}

}  // namespace
}  // namespace satsim::runner
