#pragma once
// The one worker pool under every parallel loop of the runners: jobs 0..count-1 taken in
// index order by min(threads, count) workers on threads of their own, while the calling
// thread supervises (reports progress, writes checkpoints on a clock) until they finish.
// A thread count of 1 is the same code with one worker, so it behaves as any other.
//
// One error rule (runner/pool/first_failure.h): when jobs throw, the exception rethrown is the
// lowest-numbered failing job's, whatever the thread count and timing. Jobs below it still
// run to their end; jobs above it may be skipped.

#include <cstddef>
#include <functional>

#include "runner/pool/spare_threads.h"

namespace satsim::runner {

struct PoolLoop {
  // Checked by each worker before it takes a job (from any worker thread, so it must be
  // thread-safe); once true, no new job starts. May be empty.
  std::function<bool()> stop;
  // Called on the calling thread with the number of jobs that have ended without an error:
  // when a job ends, at the latest every 200 ms while workers run, and once after they
  // have all finished (also with zero jobs). When it throws, the workers take no new job,
  // are joined, and its exception propagates (before any job's). May be empty.
  std::function<void(std::size_t jobs_done)> supervise;
  // Threads shared with nested loops (runner/pool/spare_threads.h). `borrow`: up to
  // borrow.at_most workers beyond the loop's own, each running a job only while it holds a
  // thread taken from borrow.from and giving it back after the job. `lend_to`: each of the
  // loop's own workers that finds no job left gives it `lend_threads` threads (those its
  // jobs ran nested loops on), so the loops still running can borrow them.
  Borrowing borrow;
  SpareThreads* lend_to = nullptr;
  int lend_threads = 0;
};

// How many workers run `count` jobs on `threads` threads: at least 1, at most count.
int pool_workers(std::size_t count, int threads);

// Runs job(k) for k in [0, count) on pool_workers(count, threads) workers, and borrowed
// ones when loop.borrow lends any; returns when every worker has finished, rethrowing the
// lowest-numbered failing job's exception.
void run_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
              const PoolLoop& loop = {});

}  // namespace satsim::runner
