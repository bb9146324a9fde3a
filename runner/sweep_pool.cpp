#include "runner/sweep_pool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "runner/first_failure.h"

namespace satsim::runner {

void run_sweep_jobs(std::size_t count, int threads, const std::function<void(std::size_t, int)>& job,
                    const std::function<void(const SweepProgress&)>& progress,
                    std::chrono::steady_clock::time_point start) {
  const int all = std::max(1, threads);
  const int workers = std::max(1, std::min(all, static_cast<int>(count)));
  const int per_job = std::max(1, all / workers);

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  FirstFailure failures;  // the lowest-numbered job's error, whatever the thread count
  std::mutex m;
  std::condition_variable cv;
  auto worker = [&] {
    // Jobs are taken in index order, so every job below a failed one has started and runs
    // to its end; jobs above it are skipped by FirstFailure.
    for (std::size_t k; (k = next.fetch_add(1)) < count;) {
      bool threw = true;
      failures.run(k, [&] {
        job(k, per_job);
        threw = false;
      });
      if (threw) failed.store(true);
      done.fetch_add(1);
      cv.notify_one();
    }
  };
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<std::thread> pool;
  for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
  {
    std::unique_lock lock(m);
    while (done.load() < count && !failed.load()) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      if (progress) progress({done.load(), count, elapsed()});
    }
  }
  for (auto& th : pool) th.join();
  failures.rethrow();
  if (progress) progress({count, count, elapsed()});
}

}  // namespace satsim::runner
