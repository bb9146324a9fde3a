#include "runner/pool/worker_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "runner/pool/first_failure.h"

namespace satsim::runner {

int pool_workers(std::size_t count, int threads) {
  return static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), count)));
}

void run_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job, const PoolLoop& loop) {
  if (count == 0) {
    if (loop.supervise) loop.supervise(0);
    return;
  }
  const int workers = pool_workers(count, threads);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abandoned{false};  // the supervisor failed: no new job starts
  FirstFailure failures;
  std::mutex m;
  std::condition_variable cv;
  std::size_t done = 0;  // jobs ended without an error
  int exited = 0;
  auto worker = [&] {
    // Jobs are taken in index order, so every job below a failed one has started and runs
    // to its end: the lowest failing job is always found.
    for (std::size_t k; !abandoned.load() && !(loop.stop && loop.stop()) && (k = next.fetch_add(1)) < count;) {
      bool ok = false;
      failures.run(k, [&] {
        job(k);
        ok = true;
      });
      {
        std::lock_guard lock(m);
        done += ok ? 1 : 0;
      }
      cv.notify_all();
    }
    {
      std::lock_guard lock(m);
      ++exited;
    }
    cv.notify_all();
  };

  std::vector<std::thread> pool;
  std::exception_ptr supervisor_error;
  // Joinable threads must be joined before any exception leaves this frame (else the
  // process ends in std::terminate): a thread that cannot start, or a supervisor that
  // throws, abandons the loop, and the error goes on after the join.
  try {
    for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
    if (loop.supervise) {
      std::unique_lock lock(m);
      while (exited < workers) {
        const std::size_t seen = done;
        cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return exited == workers || done != seen; });
        if (exited == workers) break;
        const std::size_t now_done = done;
        lock.unlock();  // workers may end jobs while the supervisor works
        loop.supervise(now_done);
        lock.lock();
      }
    }
  } catch (...) {
    supervisor_error = std::current_exception();
    abandoned.store(true);
  }
  for (auto& th : pool) th.join();
  if (supervisor_error) std::rethrow_exception(supervisor_error);
  if (loop.supervise) loop.supervise(done);
  failures.rethrow();
}

}  // namespace satsim::runner
