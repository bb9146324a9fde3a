// The meeting point of a gridworld run's workers and its checkpointing coordinator
// (runner/gridworld/learner_board.h): what a worker posts, when a gate stops, and what a snapshot
// sees. Threads meet through the board itself, never through sleeps, so no test depends on
// timing.
#include "runner/gridworld/learner_board.h"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

LearnerProgress at_epoch(int epochs_done) {
  LearnerProgress p;
  p.epochs_done = epochs_done;
  return p;
}

TEST(LearnerBoard, CountsTheLearnersFinishedBeforeAResume) {
  std::vector<LearnerSlot> slots(4);
  slots[1].status = LearnerSlot::Status::Finished;
  slots[3].status = LearnerSlot::Status::Finished;
  slots[2].status = LearnerSlot::Status::InProgress;
  LearnerBoard board(slots);
  EXPECT_EQ(board.finished(), 2u);
}

TEST(EpochGate, WithoutABoardNeverStopsNorAsksForProgress) {
  EpochGate gate;
  int asked = 0;
  for (int epoch = 0; epoch < 3; ++epoch) EXPECT_FALSE(gate.stop_here(0, [&] { return ++asked, at_epoch(epoch); }));
  EXPECT_EQ(asked, 0);
}

TEST(EpochGate, PostsNothingUntilTheCoordinatorAsks) {
  std::vector<LearnerSlot> slots(1);
  LearnerBoard board(slots);
  EpochGate gate(board, 0);
  int asked = 0;
  EXPECT_FALSE(gate.stop_here(0, [&] { return ++asked, at_epoch(1); }));
  EXPECT_EQ(asked, 0);
  EXPECT_EQ(slots[0].status, LearnerSlot::Status::NotStarted);  // the slot as it was
}

TEST(LearnerBoard, ASnapshotWaitsForEveryRunningLearnersPost) {
  std::vector<LearnerSlot> slots(2);
  LearnerBoard board(slots);
  std::atomic<bool> done{false};
  std::atomic<int> epoch{0};
  // Learner 0 trains on a worker and polls its gate at every epoch, as train_and_test does.
  std::thread worker([&] {
    EpochGate gate(board, 0);
    while (!done.load()) {
      const int e = epoch.fetch_add(1) + 1;
      (void)gate.stop_here(0, [&] { return at_epoch(e); });
    }
    board.finish(0, at_epoch(1000000));
  });
  // Learner 1 never started, so the snapshot does not wait for it.
  int seen_epochs = -1;
  LearnerSlot::Status seen_status{};
  while (epoch.load() == 0) std::this_thread::yield();  // the worker's gate exists
  board.snapshot([&](const std::vector<LearnerSlot>& s) {
    seen_status = s[0].status;
    seen_epochs = s[0].progress.epochs_done;
    EXPECT_EQ(s[1].status, LearnerSlot::Status::NotStarted);
  });
  EXPECT_EQ(seen_status, LearnerSlot::Status::InProgress);
  EXPECT_GE(seen_epochs, 1);
  EXPECT_LE(seen_epochs, epoch.load());  // a real epoch boundary of the worker, not a later one
  done.store(true);
  worker.join();
  EXPECT_EQ(slots[0].status, LearnerSlot::Status::Finished);
  EXPECT_EQ(slots[0].progress.epochs_done, 1000000);
  EXPECT_EQ(board.finished(), 1u);
}

TEST(LearnerBoard, AbandonStopsARunningLearnerAfterItPostsAndTakesNoNewOne) {
  std::vector<LearnerSlot> slots(1);
  LearnerBoard board(slots);
  EpochGate gate(board, 0);
  EXPECT_FALSE(board.abandoned());
  board.abandon();
  EXPECT_TRUE(board.abandoned());
  EXPECT_TRUE(gate.stop_here(0, [] { return at_epoch(7); }));  // stops at its next boundary...
  EXPECT_EQ(slots[0].status, LearnerSlot::Status::InProgress);  // ... having posted where it was
  EXPECT_EQ(slots[0].progress.epochs_done, 7);
  board.leave(0);
  EXPECT_EQ(board.finished(), 0u);
}

LearnerProgress with_steps(std::uint64_t env_steps) {
  LearnerProgress p;
  p.trace.env_steps = env_steps;
  return p;
}

TEST(LearnerBoard, CountsStepsForTheEtaResumedOnesWholeAndThisProcesssAlone) {
  // Resumed: learner 0 finished at 1000 steps, learner 1 saved mid-way at 300; 2 and 3 not started.
  std::vector<LearnerSlot> slots(4);
  slots[0] = {LearnerSlot::Status::Finished, with_steps(1000)};
  slots[1] = {LearnerSlot::Status::InProgress, with_steps(300)};
  LearnerBoard board(slots);
  LearnerCounts c = board.counts();
  EXPECT_EQ(c.finished, 1u);
  EXPECT_EQ(c.steps, 1300u);      // the checkpoint's, finished or not
  EXPECT_EQ(c.steps_taken, 0u);   // nothing taken by this process yet

  // Learner 1 goes on; its gate publishes once it is kPublishSteps past what it published (0).
  EpochGate gate1(board, 1);
  EXPECT_FALSE(gate1.stop_here(kPublishSteps - 1, [] { return at_epoch(1); }));
  EXPECT_EQ(board.counts().steps_taken, 0u) << "not published below kPublishSteps";
  EXPECT_FALSE(gate1.stop_here(kPublishSteps + 300, [] { return at_epoch(2); }));
  c = board.counts();
  EXPECT_EQ(c.steps, 1000 + kPublishSteps + 300);
  EXPECT_EQ(c.steps_taken, kPublishSteps);  // its steps less the 300 it was resumed with

  // Learner 2 starts and finishes at 500 steps: finishing publishes its whole count.
  EpochGate gate2(board, 2);
  board.finish(2, with_steps(500));
  c = board.counts();
  EXPECT_EQ(c.finished, 2u);
  EXPECT_EQ(c.steps, 1500 + kPublishSteps + 300);
  EXPECT_EQ(c.steps_taken, kPublishSteps + 500);
}

}  // namespace
}  // namespace satsim::runner
