// The runs of a sweep on the worker pool (runner/sweep/jobs.h): each job gets its share of
// the threads, a worker with no run left lends its thread to the last run, progress ends at
// every run done. The pool's own rules are tested in worker_pool_test.cpp.
#include "runner/sweep/jobs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "runner/pool/worker_pool.h"
#include "tests/support/flag.h"

namespace satsim::runner {
namespace {

TEST(SweepJobs, EveryJobRunsOnceWithItsShareOfThreads) {
  for (int threads : {1, 2, 7}) {
    std::vector<std::atomic<int>> runs(5);
    std::atomic<int> per_job_seen{0};
    run_sweep_jobs(5, threads, [&](std::size_t k, int per_job, const Borrowing&) {
      ++runs[k];
      per_job_seen = per_job;
    }, nullptr, std::chrono::steady_clock::now());
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads << " threads";
    // 7 threads over 5 jobs: 5 workers, 7 / 5 = 1 thread each; 2 over 5: 2 workers, 1 each.
    EXPECT_EQ(per_job_seen.load(), 1) << threads << " threads";
  }
  std::atomic<int> per_job_seen{0};
  run_sweep_jobs(2, 8, [&](std::size_t, int per_job, const Borrowing&) { per_job_seen = per_job; }, nullptr,
                 std::chrono::steady_clock::now());
  EXPECT_EQ(per_job_seen.load(), 4);  // 2 workers share 8 threads
}

using test::Flag;

// 2 runs on 2 threads, one thread each. Run 0 ends at once; run 1's inner loop has one
// thread of its own and two jobs that each wait for the other to start, so it can end only
// when run 0's worker, finding no run left, lends run 1 its thread.
TEST(SweepJobs, AWorkerWithNoRunLeftLendsItsThreadToTheLastRun) {
  Flag started[2];
  bool met[2] = {false, false};
  int own_threads = 0;
  int may_borrow = 0;
  run_sweep_jobs(2, 2, [&](std::size_t k, int per_job, const Borrowing& borrowing) {
    if (k == 0) return;
    own_threads = per_job;
    may_borrow = borrowing.at_most;
    PoolLoop inner;
    inner.borrow = borrowing;
    run_jobs(2, per_job, [&](std::size_t j) {
      started[j].raise();
      met[j] = started[1 - j].wait();
    }, inner);
  }, nullptr, std::chrono::steady_clock::now());
  EXPECT_EQ(own_threads, 1);
  EXPECT_EQ(may_borrow, 1);  // the rest of the 2 threads
  EXPECT_TRUE(met[0] && met[1]) << "the two inner jobs never ran at the same time";
}

TEST(SweepJobs, ProgressEndsWithEveryRunDone) {
  for (int threads : {1, 2}) {
    std::vector<SweepProgress> seen;
    run_sweep_jobs(3, threads, [](std::size_t, int, const Borrowing&) {}, [&](const SweepProgress& p) { seen.push_back(p); },
                   std::chrono::steady_clock::now());
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().done, 3u);
    EXPECT_EQ(seen.back().pending, 3u);
  }
}

TEST(SweepJobs, TheLowestNumberedFailingRunsErrorGoesOn) {
  for (int threads : {1, 2}) {
    std::string error = "no error";
    try {
      run_sweep_jobs(6, threads, [](std::size_t k, int, const Borrowing&) {
        if (k == 1 || k == 4) throw std::runtime_error("run " + std::to_string(k));
      }, nullptr, std::chrono::steady_clock::now());
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    EXPECT_EQ(error, "run 1") << threads << " threads";
  }
}

}  // namespace
}  // namespace satsim::runner
