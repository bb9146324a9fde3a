// The one worker pool (runner/pool/worker_pool.h): every job once on any thread count, the
// lowest-numbered failing job's error whatever the order in time, the stop condition, and
// a supervisor that throws. Orders in time are forced through flags the jobs wait on,
// never hoped for with sleeps; the waits are bounded so a broken pool fails, not hangs.
#include "runner/pool/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/flag.h"

namespace satsim::runner {
namespace {

using test::Flag;

TEST(WorkerPool, EveryJobRunsExactlyOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 4}) {
    for (std::size_t count : {1u, 2u, 10u, 100u}) {
      std::vector<std::atomic<int>> runs(count);
      std::vector<std::size_t> supervised;
      PoolLoop loop;
      loop.supervise = [&](std::size_t done) { supervised.push_back(done); };
      run_jobs(count, threads, [&](std::size_t k) { ++runs[k]; }, loop);
      for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(runs[k].load(), 1) << threads << " threads, job " << k;
      ASSERT_FALSE(supervised.empty());
      EXPECT_EQ(supervised.back(), count) << "the last call, after the workers, sees every job done";
    }
  }
}

TEST(WorkerPool, ZeroJobsRunNothingAndSuperviseOnce) {
  for (int threads : {1, 2}) {
    int jobs = 0;
    std::vector<std::size_t> supervised;
    PoolLoop loop;
    loop.supervise = [&](std::size_t done) { supervised.push_back(done); };
    run_jobs(0, threads, [&](std::size_t) { ++jobs; }, loop);
    EXPECT_EQ(jobs, 0);
    EXPECT_EQ(supervised, std::vector<std::size_t>{0});
  }
}

TEST(WorkerPool, WorkersAreAtLeastOneAndAtMostTheJobs) {
  EXPECT_EQ(pool_workers(0, 4), 1);
  EXPECT_EQ(pool_workers(3, 8), 3);
  EXPECT_EQ(pool_workers(10, 2), 2);
  EXPECT_EQ(pool_workers(10, 0), 1);
}

// Jobs 3 and 7 throw. On more than one thread job 7 throws first in time: job 3 waits until
// the worker that ran job 7 comes back for its next job (its error is then recorded). On
// one thread job 3 runs first and cannot wait for job 7, which comes after it.
TEST(WorkerPool, TheLowestNumberedFailingJobsErrorWinsWhateverTheOrderInTime) {
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    std::vector<std::atomic<int>> runs(10);
    std::atomic<std::thread::id> seven_thread{};
    Flag seven_recorded;
    bool waited = false;
    PoolLoop loop;
    loop.stop = [&] {
      // Checked before a worker takes a job: from job 7's worker, after it failed.
      if (seven_thread.load() == std::this_thread::get_id()) seven_recorded.raise();
      return false;
    };
    std::string error = "no error";
    try {
      run_jobs(
          10, threads,
          [&](std::size_t k) {
            ++runs[k];
            if (k == 3) {
              if (threads > 1) waited = seven_recorded.wait();
              throw std::runtime_error("job 3");
            }
            if (k == 7) {
              seven_thread = std::this_thread::get_id();
              throw std::runtime_error("job 7");
            }
          },
          loop);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    EXPECT_EQ(error, "job 3");
    if (threads > 1) {
      EXPECT_TRUE(waited) << "job 7 threw first";
    }
    for (std::size_t k = 0; k <= 3; ++k) EXPECT_EQ(runs[k].load(), 1) << "job " << k << " is below the failure";
    for (std::size_t k = 4; k < 10; ++k) EXPECT_LE(runs[k].load(), 1) << "job " << k;
    if (threads == 1) {
      for (std::size_t k = 4; k < 10; ++k) EXPECT_EQ(runs[k].load(), 0) << "job " << k << " is skipped";
    }
  }
}

TEST(WorkerPool, NoJobStartsOnceTheStopConditionHolds) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> runs(50);
    std::atomic<bool> stop{false};
    PoolLoop loop;
    loop.stop = [&] { return stop.load(); };
    run_jobs(
        50, threads,
        [&](std::size_t k) {
          ++runs[k];
          if (k == 2) stop = true;
        },
        loop);
    for (std::size_t k = 0; k <= 2; ++k) EXPECT_EQ(runs[k].load(), 1) << threads << " threads, job " << k;
    int ran = 0;
    for (auto& r : runs) {
      EXPECT_LE(r.load(), 1);
      ran += r.load();
    }
    // On one thread the order is fixed: nothing after job 2. On more, other workers may have
    // run ahead before job 2 raised the stop, so only "at most once" holds.
    if (threads == 1) {
      EXPECT_EQ(ran, 3);
    }
  }
}

// The supervisor throws while every worker is inside a job (the jobs wait for it): the
// exception propagates from run_jobs, and only after every job that started has ended.
TEST(WorkerPool, ASupervisorErrorJoinsTheWorkersAndPropagates) {
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    std::atomic<int> started{0}, ended{0};
    Flag supervisor_threw;
    PoolLoop loop;
    loop.supervise = [&](std::size_t) {
      supervisor_threw.raise();
      throw std::runtime_error("checkpoint not written");
    };
    std::string error = "no error";
    try {
      run_jobs(
          1000, threads,
          [&](std::size_t) {
            ++started;
            EXPECT_TRUE(supervisor_threw.wait());
            ++ended;
          },
          loop);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    EXPECT_EQ(error, "checkpoint not written");
    EXPECT_EQ(started.load(), ended.load()) << "no job is still running";
    EXPECT_GE(started.load(), 1);
  }
}

// Borrowing (runner/pool/spare_threads.h): a borrowed worker runs a job only while it holds
// a spare thread, gives it back after, and leaves once no job is left.
TEST(WorkerPool, WithNoSpareThreadEveryJobRunsOnTheOwnWorker) {
  SpareThreads spare(0);
  PoolLoop loop;
  loop.borrow = {&spare, 3};
  std::mutex m;
  std::set<std::thread::id> ran_on;
  std::vector<std::atomic<int>> runs(20);
  run_jobs(20, 1, [&](std::size_t k) {
    ++runs[k];
    std::lock_guard lock(m);
    ran_on.insert(std::this_thread::get_id());
  }, loop);
  for (auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_EQ(ran_on.size(), 1u) << "a borrowed worker ran a job with no thread to borrow";
  EXPECT_EQ(spare.spare(), 0);
}

// One thread of its own and one spare: the two jobs each wait for the other to start, so
// both end only if the borrowed worker runs beside the own one. The thread is given back.
TEST(WorkerPool, ABorrowedThreadRunsBesideTheOwnWorkerAndIsGivenBack) {
  SpareThreads spare(1);
  PoolLoop loop;
  loop.borrow = {&spare, 1};
  Flag started[2];
  bool met[2] = {false, false};
  run_jobs(2, 1, [&](std::size_t k) {
    started[k].raise();
    met[k] = started[1 - k].wait();
  }, loop);
  EXPECT_TRUE(met[0] && met[1]);
  EXPECT_EQ(spare.spare(), 1);
}

TEST(WorkerPool, TheLowestFailingJobsErrorWinsWithBorrowedWorkersToo) {
  SpareThreads spare(2);
  PoolLoop loop;
  loop.borrow = {&spare, 2};
  std::string error = "no error";
  try {
    run_jobs(8, 1, [](std::size_t k) {
      if (k == 2 || k == 5) throw std::runtime_error("job " + std::to_string(k));
    }, loop);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "job 2");
  EXPECT_EQ(spare.spare(), 2);
}

// Each of the 2 own workers of a 3-job loop finds no job left once and lends its 2 threads.
TEST(WorkerPool, AnOwnWorkerWithNoJobLeftLendsItsThreads) {
  SpareThreads spare(0);
  PoolLoop loop;
  loop.lend_to = &spare;
  loop.lend_threads = 2;
  run_jobs(3, 2, [](std::size_t) {}, loop);
  EXPECT_EQ(spare.spare(), 4);
}

}  // namespace
}  // namespace satsim::runner
