// Threads lent between nested loops (runner/pool/spare_threads.h): taking counts down,
// giving counts up and wakes a waiting taker, and a taker leaves with nothing once its
// give_up holds. Waits are bounded by a minute: a safety net, not a timing.
#include "runner/pool/spare_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace satsim::runner {
namespace {

// give_up for a waiting take: true once `flag` is set, or after a minute (a broken
// SpareThreads then fails the test instead of hanging it).
auto until(const std::atomic<bool>& flag) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  return [&flag, deadline] { return flag.load() || std::chrono::steady_clock::now() > deadline; };
}

TEST(SpareThreads, TakingCountsDownAndGivingCountsUp) {
  SpareThreads spare(2);
  const auto never = [] { return false; };
  EXPECT_TRUE(spare.take(never));
  EXPECT_EQ(spare.spare(), 1);
  spare.give(3);
  EXPECT_EQ(spare.spare(), 4);
  spare.give(0);
  spare.give(-1);  // nothing to give
  EXPECT_EQ(spare.spare(), 4);
  EXPECT_EQ(SpareThreads(-2).spare(), 0);
}

TEST(SpareThreads, ATakerWhoseGiveUpHoldsTakesNothing) {
  SpareThreads spare(1);
  EXPECT_FALSE(spare.take([] { return true; }));
  EXPECT_EQ(spare.spare(), 1);
}

TEST(SpareThreads, AWaitingTakerGetsTheThreadGivenLater) {
  SpareThreads spare(0);
  std::atomic<bool> never{false};
  bool took = false;
  std::thread taker([&] { took = spare.take(until(never)); });
  spare.give(1);
  taker.join();
  EXPECT_TRUE(took);
  EXPECT_EQ(spare.spare(), 0);
}

TEST(SpareThreads, AWaitingTakerLeavesOnceItsGiveUpHolds) {
  SpareThreads spare(0);
  std::atomic<bool> no_job_left{false};
  bool took = true;
  std::thread taker([&] { took = spare.take(until(no_job_left)); });
  no_job_left = true;
  spare.wake();
  taker.join();
  EXPECT_FALSE(took);
  EXPECT_EQ(spare.spare(), 0);
}

}  // namespace
}  // namespace satsim::runner
