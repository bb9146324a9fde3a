#include "runner/sweep_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace satsim::runner {
namespace {

std::string error_of(std::size_t count, int threads, const std::function<void(std::size_t, int)>& job) {
  try {
    run_sweep_jobs(count, threads, job, nullptr, std::chrono::steady_clock::now());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPool, EveryJobRunsOnceWithItsShareOfThreads) {
  for (int threads : {1, 2, 7}) {
    std::vector<std::atomic<int>> runs(5);
    std::atomic<int> per_job_seen{0};
    run_sweep_jobs(5, threads, [&](std::size_t k, int per_job) {
      ++runs[k];
      per_job_seen = per_job;
    }, nullptr, std::chrono::steady_clock::now());
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads << " threads";
    // 7 threads over 5 jobs: 5 workers, 7 / 5 = 1 thread each; 2 over 5: 2 workers, 1 each.
    EXPECT_EQ(per_job_seen.load(), 1) << threads << " threads";
  }
  std::atomic<int> per_job_seen{0};
  run_sweep_jobs(2, 8, [&](std::size_t, int per_job) { per_job_seen = per_job; }, nullptr,
                 std::chrono::steady_clock::now());
  EXPECT_EQ(per_job_seen.load(), 4);  // 2 workers share 8 threads
}

TEST(SweepPool, TheLowestNumberedJobsErrorWinsOnOneAndTwoThreads) {
  // Job 3 throws first in time; job 1 throws only once job 3 has. The rule is the lowest
  // index, so job 1's error, on any thread count.
  for (int threads : {1, 2}) {
    std::atomic<bool> three_threw{false};
    const std::string e = error_of(6, threads, [&](std::size_t k, int) {
      if (k == 1) {
        // On 2 threads job 3 runs on the other worker; wait for it (bounded, so a broken
        // pool fails the test instead of hanging it). On 1 thread job 3 comes later.
        for (int i = 0; threads > 1 && !three_threw.load() && i < 10000; ++i)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        throw std::runtime_error("job 1");
      }
      if (k == 3) {
        three_threw = true;
        throw std::runtime_error("job 3");
      }
    });
    EXPECT_EQ(e, "job 1") << threads << " threads";
  }
}

TEST(SweepPool, JobsAboveAFailureAreSkippedAndThoseBelowRun) {
  std::vector<std::atomic<int>> runs(8);
  const std::string e = error_of(8, 1, [&](std::size_t k, int) {
    ++runs[k];
    if (k == 4) throw std::runtime_error("job 4");
  });
  EXPECT_EQ(e, "job 4");
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(runs[k].load(), k <= 4 ? 1 : 0) << "job " << k;
}

}  // namespace
}  // namespace satsim::runner
