#pragma once
// The error rule of the worker pool (runner/pool/worker_pool.h), which makes the failure a
// parallel loop reports independent of the thread count: the exception of the
// lowest-numbered job that threw, in whatever order in time they threw. A job is skipped
// once a lower-numbered one has failed (its result would be thrown away); the pool takes
// jobs in index order, so every job below the first failure still runs and the lowest
// failing job is always found.

#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>

namespace satsim::runner {

class FirstFailure {
 public:
  template <class Job>
  void run(std::size_t i, Job&& job) {
    if (i > lowest_.load(std::memory_order_relaxed)) return;
    try {
      job();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (i < lowest_.load(std::memory_order_relaxed)) {
        lowest_.store(i, std::memory_order_relaxed);
        error_ = std::current_exception();
      }
    }
  }

  // Rethrows the recorded exception, if any. Call after every job has returned.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::atomic<std::size_t> lowest_{std::numeric_limits<std::size_t>::max()};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace satsim::runner
