#include "runner/sweep/jobs.h"

#include <algorithm>

#include "runner/pool/worker_pool.h"

namespace satsim::runner {

void run_sweep_jobs(std::size_t count, int threads,
                    const std::function<void(std::size_t, int, const Borrowing&)>& job,
                    const std::function<void(const SweepProgress&)>& progress,
                    std::chrono::steady_clock::time_point start) {
  // The threads left over by the workers go to the jobs: 2 runs on 8 threads, 4 each.
  const int workers = pool_workers(count, threads);
  const int per_job = std::max(1, std::max(1, threads) / workers);
  // Threads no worker holds from the start (7 threads, 2 runs: 1) are spare from the start.
  SpareThreads spare(std::max(1, threads) - workers * per_job);
  const Borrowing borrowing{&spare, std::max(1, threads) - per_job};
  PoolLoop loop;
  loop.lend_to = &spare;
  loop.lend_threads = per_job;
  if (progress)
    loop.supervise = [&](std::size_t done) {
      progress({done, count, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    };
  run_jobs(count, threads, [&](std::size_t k) { job(k, per_job, borrowing); }, loop);
}

}  // namespace satsim::runner
