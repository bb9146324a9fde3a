#pragma once
// Where the workers training one algorithm's learners meet the coordinating thread that
// checkpoints them (runner/gridworld/checkpoint.h) and times them (the learners' steps for
// the ETA, runner/gridworld/learner_eta.h).
//
// A worker owns its learner's slot while it trains it. At every epoch boundary it polls
// its EpochGate (two relaxed atomic loads); only when the coordinator has asked for a
// checkpoint (a new generation) or a stop was requested does it copy its progress onto
// the board. The coordinator asks, waits until every running learner has answered or
// ended, and encodes the slots under the lock. Learners are independent, so the slots
// need not be from one instant: each is a valid place for its learner to continue.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/stop_request.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/learner_eta.h"

namespace satsim::runner {

class LearnerBoard {
 public:
  // `slots`: the algorithm's learners, Finished / InProgress as resumed, else NotStarted.
  explicit LearnerBoard(std::vector<LearnerSlot>& slots);

  // Worker side. start() marks learner i running and returns the generation it has seen.
  std::uint32_t start(std::size_t i);
  std::uint32_t generation() const { return generation_.load(std::memory_order_relaxed); }
  void post(std::size_t i, LearnerProgress progress, std::uint32_t generation);
  void finish(std::size_t i, LearnerProgress progress);
  void leave(std::size_t i);  // learner i stopped (after a post) or failed
  // Learner i has taken `env_steps` steps in all (for the ETA: a relaxed store, no lock).
  void publish(std::size_t i, std::uint64_t env_steps) { steps_[i].store(env_steps, std::memory_order_relaxed); }
  // True once the coordinator has abandoned the run: workers take no new learner.
  bool abandoned() const { return abandoned_.load(); }

  // Coordinator side (the worker pool's supervisor, runner/pool/worker_pool.h).
  std::size_t finished() const;
  // The learners' steps for the ETA (runner/gridworld/learner_eta.h): running learners'
  // as last published, so at most kPublishSteps behind.
  LearnerCounts counts() const;
  // Makes every running learner stop at its next epoch boundary (after posting, as for a
  // stop) and the workers take no new one: the coordinator failed (a checkpoint it could
  // not write) and must join the workers before it reports the error.
  void abandon();

  // Asks every running learner for its progress, waits for the answers, then calls
  // use(slots) under the lock (workers that finish meanwhile wait for it).
  template <class Use>
  void snapshot(Use&& use) {
    std::unique_lock lock(mutex_);
    const std::uint32_t g = generation_.fetch_add(1, std::memory_order_relaxed) + 1;
    cv_.wait(lock, [&] {
      for (std::size_t i = 0; i < slots_.size(); ++i)
        if (running_[i] && posted_[i] != g) return false;
      return true;
    });
    use(static_cast<const std::vector<LearnerSlot>&>(slots_));
  }

 private:
  std::vector<LearnerSlot>& slots_;
  std::vector<std::uint32_t> posted_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> steps_;  // per learner, published
  std::vector<std::uint64_t> steps_at_start_;              // per learner, as resumed
  std::vector<char> running_;
  std::size_t finished_ = 0;
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<bool> abandoned_{false};
  mutable std::mutex mutex_;
  std::condition_variable cv_;
};

// How often a running learner publishes its steps: every 2^16 steps (about a millisecond
// of training), so the store costs nothing beside them and the ETA is never far behind.
inline constexpr std::uint64_t kPublishSteps = std::uint64_t{1} << 16;

// A learner's view of the board, polled at every epoch boundary.
class EpochGate {
 public:
  EpochGate() = default;  // no board: never posts and never stops (run_learner)
  EpochGate(LearnerBoard& board, std::size_t index) : board_(&board), index_(index), seen_(board.start(index)) {}

  // True when the run is stopping; `progress()` (a LearnerProgress) has then been posted.
  // `env_steps`: the learner's steps so far, published every kPublishSteps.
  template <class Progress>
  bool stop_here(std::uint64_t env_steps, Progress&& progress) {
    if (board_ == nullptr) return false;
    if (env_steps - published_ >= kPublishSteps) [[unlikely]] {
      board_->publish(index_, env_steps);
      published_ = env_steps;
    }
    const bool stop = stop_requested();
    const std::uint32_t g = board_->generation();
    if (!stop && g == seen_) [[likely]]
      return false;
    board_->post(index_, progress(), g);
    seen_ = g;
    return stop || board_->abandoned();  // abandon() also starts a new generation
  }

 private:
  LearnerBoard* board_ = nullptr;
  std::size_t index_ = 0;
  std::uint32_t seen_ = 0;
  std::uint64_t published_ = 0;
};

}  // namespace satsim::runner
