#include "runner/sweep/jobs.h"

#include <algorithm>

#include "runner/pool/worker_pool.h"

namespace satsim::runner {

void run_sweep_jobs(std::size_t count, int threads, const std::function<void(std::size_t, int)>& job,
                    const std::function<void(const SweepProgress&)>& progress,
                    std::chrono::steady_clock::time_point start) {
  // The threads left over by the workers go to the jobs: 2 runs on 8 threads, 4 each.
  const int per_job = std::max(1, std::max(1, threads) / pool_workers(count, threads));
  PoolLoop loop;
  if (progress)
    loop.supervise = [&](std::size_t done) {
      progress({done, count, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    };
  run_jobs(count, threads, [&](std::size_t k) { job(k, per_job); }, loop);
}

}  // namespace satsim::runner
