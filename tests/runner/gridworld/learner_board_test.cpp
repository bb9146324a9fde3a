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
  for (int epoch = 0; epoch < 3; ++epoch) EXPECT_FALSE(gate.stop_here([&] { return ++asked, at_epoch(epoch); }));
  EXPECT_EQ(asked, 0);
}

TEST(EpochGate, PostsNothingUntilTheCoordinatorAsks) {
  std::vector<LearnerSlot> slots(1);
  LearnerBoard board(slots);
  EpochGate gate(board, 0);
  int asked = 0;
  EXPECT_FALSE(gate.stop_here([&] { return ++asked, at_epoch(1); }));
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
      (void)gate.stop_here([&] { return at_epoch(e); });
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
  EXPECT_TRUE(gate.stop_here([] { return at_epoch(7); }));  // stops at its next boundary...
  EXPECT_EQ(slots[0].status, LearnerSlot::Status::InProgress);  // ... having posted where it was
  EXPECT_EQ(slots[0].progress.epochs_done, 7);
  board.leave(0);
  EXPECT_EQ(board.finished(), 0u);
}

}  // namespace
}  // namespace satsim::runner
