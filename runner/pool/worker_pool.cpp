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
  const int own = pool_workers(count, threads);
  const int borrowers = loop.borrow.from == nullptr
                            ? 0
                            : static_cast<int>(std::min<std::size_t>(
                                  static_cast<std::size_t>(std::max(0, loop.borrow.at_most)), count - own));
  const int workers = own + borrowers;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abandoned{false};  // the supervisor failed: no new job starts
  FirstFailure failures;
  std::mutex m;
  std::condition_variable cv;
  std::size_t done = 0;  // jobs ended without an error
  int exited = 0;
  const auto no_new_job = [&] { return abandoned.load() || (loop.stop && loop.stop()); };
  // Takes the next job and runs it; false when none is left or none may start. Jobs are
  // taken in index order, so every job below a failed one has started and runs to its end:
  // the lowest failing job is always found.
  const auto run_next = [&]() -> bool {
    std::size_t k;
    if (no_new_job() || (k = next.fetch_add(1)) >= count) return false;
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
    return true;
  };
  const auto exit_worker = [&] {
    {
      std::lock_guard lock(m);
      ++exited;
    }
    cv.notify_all();
  };
  auto own_worker = [&] {
    while (run_next()) {
    }
    if (loop.borrow.from != nullptr) loop.borrow.from->wake();  // this loop's borrowers may leave
    if (loop.lend_to != nullptr) loop.lend_to->give(loop.lend_threads);
    exit_worker();
  };
  // A borrowed thread runs one job and goes back, so the threads flow to whichever loop
  // still has jobs; it waits only while this loop has jobs it may start.
  auto borrowed_worker = [&] {
    const auto nothing_left = [&] { return no_new_job() || next.load() >= count; };
    while (loop.borrow.from->take(nothing_left)) {
      const bool ran = run_next();
      loop.borrow.from->give(1);
      if (!ran) break;
    }
    exit_worker();
  };

  std::vector<std::thread> pool;
  std::exception_ptr supervisor_error;
  // Joinable threads must be joined before any exception leaves this frame (else the
  // process ends in std::terminate): a thread that cannot start, or a supervisor that
  // throws, abandons the loop, and the error goes on after the join.
  try {
    for (int t = 0; t < workers; ++t) {
      if (t < own)
        pool.emplace_back(own_worker);
      else
        pool.emplace_back(borrowed_worker);
    }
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
