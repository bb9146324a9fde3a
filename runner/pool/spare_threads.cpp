#include "runner/pool/spare_threads.h"

#include <chrono>

namespace satsim::runner {

SpareThreads::SpareThreads(int spare) : spare_(spare < 0 ? 0 : spare) {}

void SpareThreads::give(int n) {
  if (n <= 0) return;
  {
    std::lock_guard lock(mutex_);
    spare_ += n;
  }
  changed_.notify_all();
}

bool SpareThreads::take(const std::function<bool()>& give_up) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (give_up()) return false;
    if (spare_ > 0) {
      --spare_;
      return true;
    }
    changed_.wait_for(lock, std::chrono::milliseconds(200));
  }
}

void SpareThreads::wake() {
  { std::lock_guard lock(mutex_); }
  changed_.notify_all();
}

int SpareThreads::spare() const {
  std::lock_guard lock(mutex_);
  return spare_;
}

}  // namespace satsim::runner
