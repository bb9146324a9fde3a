// The ETA of gridworld learners (runner/gridworld/learner_eta.h), with every figure worked
// by hand: learners left times steps per learner finished, over steps per thread-second,
// over every worker's threads.
#include "runner/gridworld/learner_eta.h"

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

using learner::Algorithm;

TEST(LearnerEta, UnknownUntilALearnerHasFinishedAndAStepIsTimed) {
  LearnerEta eta({{{Algorithm::Greedy}, 4}}, 1);
  EXPECT_FALSE(eta.eta_s().has_value());
  eta.start(0, 0.0, 1);
  eta.report(0, 0, {0, 500, 500}, 5.0);  // steps timed, but no learner finished
  EXPECT_FALSE(eta.eta_s().has_value());
  eta.report(0, 0, {1, 900, 900}, 9.0);  // 900 steps in 9 s: 100 a second
  // 900 steps for 1 learner finished: 3 left at 900, 27 s.
  ASSERT_TRUE(eta.eta_s().has_value());
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 27.0);
}

TEST(LearnerEta, InAFreshRunOfOneAlgorithmItIsTheTimePerLearnerFinished) {
  // 10 s on 2 threads, 4 of 20 learners finished: 5 thread-s a learner, 16 left, 40 s.
  LearnerEta eta({{{Algorithm::Softmax}, 20}}, 2);
  eta.start(0, 0.0, 2);
  eta.report(0, 0, {4, 7000, 7000}, 10.0);
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 40.0);
}

TEST(LearnerEta, AResumedRunCountsItsCheckpointsStepsAndTimesOnlyThisProcess) {
  // The K = 1000 bench's greedy rc 0.9 run at its last resume: 681 of 1000 learners
  // finished, with 681e9 steps (1e9 each); 10 s later 5 short ones more and 1e9 steps
  // taken on 2 threads.
  LearnerEta eta({{{Algorithm::Greedy}, 1000}}, 2);
  eta.start(0, 100.0, 2);
  eta.report(0, 0, {681, 681'000'000'000, 0}, 100.0);  // the first report: the checkpoint's learners
  EXPECT_FALSE(eta.eta_s().has_value()) << "no step timed yet";
  eta.report(0, 0, {686, 682'000'000'000, 1'000'000'000}, 110.0);
  // Rate: 1e9 steps over 10 s x 2 threads, 5e7 a thread-second. Per learner: 682e9 / 686.
  // Left: 314 learners. Counting learners since the resume would say 5 in 20 thread-s:
  // 314 x 4 / 2 = 628 s, where this says 314 x 994 M / 5e7 / 2, about 3122 s.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 314 * (682e9 / 686) / 5e7 / 2);
}

TEST(LearnerEta, EachAlgorithmGoesAtItsOwnRateAndTakesItsStepsFromTheOtherRuns) {
  // Two runs on one thread each, two threads in all: run 0 trains greedy then softmax,
  // run 1 softmax; 2 learners an algorithm.
  LearnerEta eta({{{Algorithm::Greedy, Algorithm::Softmax}, 2}, {{Algorithm::Softmax}, 2}}, 2);
  eta.start(0, 0.0, 1);
  eta.start(1, 0.0, 1);
  eta.report(0, 0, {2, 200, 200}, 2.0);  // greedy: 100 steps a second, 100 a learner
  eta.report(1, 0, {1, 80, 80}, 4.0);    // softmax: 20 steps a second, 80 for its 1 finished
  // Run 0's softmax learners take run 1's 80 steps each: 160 steps, 8 s. Run 1's last: 80, 4 s.
  // 12 thread-s over 2 threads.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 6.0);
  // Run 0 moves on to softmax: its steps count from 0 again, and 40 in 4 s join softmax's rate.
  eta.report(0, 1, {0, 40, 40}, 6.0);
  // Softmax: 120 steps in 8 thread-s, 15 a second. Left: 3 learners at 80 steps: 240 / 15 / 2.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 240.0 / 15 / 2);
  eta.report(0, 0, {2, 200, 200}, 7.0);  // an algorithm already left behind: ignored
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 240.0 / 15 / 2);
}

TEST(LearnerEta, AnAlgorithmMeasuredNowhereTakesTheMeanOfTheMeasuredAtTheMeanRate) {
  LearnerEta eta({{{Algorithm::Greedy, Algorithm::Satisficing}, 1}, {{Algorithm::Softmax}, 2}}, 1);
  eta.start(0, 0.0, 1);
  eta.start(1, 0.0, 1);
  eta.report(0, 0, {1, 100, 100}, 1.0);   // greedy: 100 steps in 1 s
  eta.report(1, 0, {1, 300, 300}, 6.0);   // softmax: 300 steps in 6 s
  // Satisficing, finished nowhere: the mean of greedy's 100 and softmax's 300 a learner, at
  // the rate of all steps, 400 in 7 thread-s. Softmax's last learner: 300 steps at 50 a second.
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 200.0 / (400.0 / 7) + 300.0 / 50);
}

TEST(LearnerEta, AFinishedRunHasNothingLeft) {
  LearnerEta eta({{{Algorithm::Greedy}, 2}}, 4);
  eta.start(0, 0.0, 4);
  eta.report(0, 0, {2, 300, 300}, 3.0);
  EXPECT_DOUBLE_EQ(*eta.eta_s(), 0.0);
}

}  // namespace
}  // namespace satsim::runner
