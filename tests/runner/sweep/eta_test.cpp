// The algorithm-weighted ETA of a sweep (runner/sweep/eta.h), with costs worked by hand.
#include "runner/sweep/eta.h"

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

using learner::Algorithm;

TEST(SweepEta, UnknownUntilALearnerIsMeasured) {
  SweepEta eta({{{Algorithm::Greedy}, 2}}, 1);
  EXPECT_FALSE(eta.eta_s().has_value());
  eta.start(0, 0.0, 1);
  eta.report(0, 0, 5.0);  // nothing finished yet
  EXPECT_FALSE(eta.eta_s().has_value());
}

TEST(SweepEta, WeightsTheLearnersLeftByTheirAlgorithmsCost) {
  // Two runs on one thread each, two workers: run 0 trains greedy then softmax, 2 learners each;
  // run 1 trains softmax only, 2 learners.
  SweepEta eta({{{Algorithm::Greedy, Algorithm::Softmax}, 2}, {{Algorithm::Softmax}, 2}}, 2);
  eta.start(0, 0.0, 1);
  eta.start(1, 0.0, 1);
  eta.report(0, 2, 2.0);   // greedy: 2 learners in 2 s -> 1 s each
  eta.report(1, 1, 10.0);  // softmax: 1 learner in 10 s -> 10 s each
  // Left: run 0's 2 softmax learners (20 s) and run 1's last (10 s): 30 thread-s over 2 threads.
  ASSERT_TRUE(eta.eta_s().has_value());
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 15.0);
  // A learner count alone would say 3 of 6 done in 10 s: 10 s more on this pace.
  eta.report(0, 3, 12.0);  // run 0's first softmax learner: 10 s (from 2 s to 12 s)
  // Softmax: 2 learners, 20 s -> 10 s each; left: 1 + 1 softmax learners = 20 thread-s.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 10.0);
}

TEST(SweepEta, AnAlgorithmNotYetMeasuredCostsTheMeanOfTheMeasured) {
  SweepEta eta({{{Algorithm::Greedy, Algorithm::Satisficing}, 1}, {{Algorithm::Softmax}, 1}}, 1);
  eta.start(0, 0.0, 1);
  eta.start(1, 0.0, 1);
  eta.report(0, 1, 2.0);  // greedy 2 s
  eta.report(1, 1, 6.0);  // softmax 6 s; run 1 is done
  // Left: run 0's satisficing learner, unmeasured: the mean of 2 and 6.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 4.0);
}

TEST(SweepEta, ChargesARunsThreadsAndIgnoresRepeatedReports) {
  SweepEta eta({{{Algorithm::Greedy}, 4}}, 2);
  eta.start(0, 0.0, 2);
  eta.report(0, 2, 3.0);  // 2 learners in 3 s on 2 threads: 3 thread-s each
  eta.report(0, 2, 9.0);  // no new learner: not charged
  eta.report(0, 1, 9.0);  // a count going back is ignored too
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 2 * 3.0 / 2);  // 2 left x 3 thread-s over 2 threads
}

TEST(SweepEta, AResumedRunsCheckpointedLearnersAreNotChargedToThisCall) {
  // 948 of 1000 learners finished before the stop; 10 more in the first 10 s after it: 1 s
  // each, so the 42 left take 42 s. Charging the 10 s to all 958 would say 0.44 s.
  SweepEta eta({{{Algorithm::Softmax}, 1000}}, 1);
  eta.start(0, 0.0, 1, 948);
  EXPECT_FALSE(eta.eta_s().has_value());
  eta.report(0, 948, 2.0);  // the run's first report: its checkpoint's learners, nothing new
  EXPECT_FALSE(eta.eta_s().has_value());
  eta.report(0, 958, 10.0);
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 42 * 1.0);
}

}  // namespace
}  // namespace satsim::runner
