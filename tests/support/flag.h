#pragma once
// A flag one thread raises and another waits for, so tests force an order in time between
// jobs instead of hoping for it with sleeps. The wait gives up after a minute: a safety net
// that makes a broken pool fail its test, not hang it; never a timing.

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace satsim::test {

class Flag {
 public:
  void raise() {
    {
      std::lock_guard lock(m_);
      up_ = true;
    }
    cv_.notify_all();
  }
  // True once raised; false after a minute without.
  bool wait() {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, std::chrono::minutes(1), [&] { return up_; });
  }
  bool up() {
    std::lock_guard lock(m_);
    return up_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool up_ = false;
};

}  // namespace satsim::test
