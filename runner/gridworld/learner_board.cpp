#include "runner/gridworld/learner_board.h"

#include <algorithm>

namespace satsim::runner {

LearnerBoard::LearnerBoard(std::vector<LearnerSlot>& slots)
    : slots_(slots),
      posted_(slots.size(), 0),
      steps_(std::make_unique<std::atomic<std::uint64_t>[]>(slots.size())),
      steps_at_start_(slots.size(), 0),
      running_(slots.size(), 0) {
  for (std::size_t i = 0; i < slots.size(); ++i) {
    finished_ += slots[i].status == LearnerSlot::Status::Finished ? 1 : 0;
    if (slots[i].status != LearnerSlot::Status::NotStarted) steps_at_start_[i] = slots[i].progress.trace.env_steps;
    steps_[i].store(steps_at_start_[i], std::memory_order_relaxed);
  }
}

std::uint32_t LearnerBoard::start(std::size_t i) {
  std::lock_guard lock(mutex_);
  running_[i] = 1;
  // Nothing to post for the current generation: the slot (NotStarted, or as resumed) is
  // already a valid place to continue.
  posted_[i] = generation();
  return posted_[i];
}

void LearnerBoard::post(std::size_t i, LearnerProgress progress, std::uint32_t g) {
  {
    std::lock_guard lock(mutex_);
    slots_[i].status = LearnerSlot::Status::InProgress;
    slots_[i].progress = std::move(progress);
    posted_[i] = g;
  }
  cv_.notify_all();
}

void LearnerBoard::finish(std::size_t i, LearnerProgress progress) {
  {
    std::lock_guard lock(mutex_);
    slots_[i].status = LearnerSlot::Status::Finished;
    publish(i, progress.trace.env_steps);
    slots_[i].progress = std::move(progress);
    running_[i] = 0;
    ++finished_;
  }
  cv_.notify_all();
}

void LearnerBoard::leave(std::size_t i) {
  {
    std::lock_guard lock(mutex_);
    running_[i] = 0;
  }
  cv_.notify_all();
}

void LearnerBoard::abandon() {
  abandoned_.store(true);
  // A new generation makes every gate look at the board (and so see abandoned()); the
  // lock orders the flag before the generation for the workers that take it.
  {
    std::lock_guard lock(mutex_);
    generation_.fetch_add(1, std::memory_order_relaxed);
  }
  cv_.notify_all();
}

std::size_t LearnerBoard::finished() const {
  std::lock_guard lock(mutex_);
  return finished_;
}

LearnerCounts LearnerBoard::counts() const {
  LearnerCounts c;
  {
    std::lock_guard lock(mutex_);
    c.finished = finished_;
  }
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const std::uint64_t steps = steps_[i].load(std::memory_order_relaxed);
    c.steps += steps;
    c.steps_taken += steps - std::min(steps, steps_at_start_[i]);
  }
  return c;
}

}  // namespace satsim::runner
