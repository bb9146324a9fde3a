#pragma once
// The runs of a sweep on the worker pool (runner/pool/worker_pool.h): `count` independent jobs
// taken in order by min(threads, count) workers, each job given threads / workers threads
// of its own. A worker that finds no run left lends its threads to the runs still going
// (runner/pool/spare_threads.h): each job may borrow up to the rest of `threads` for its
// inner loop, so a sweep's last runs use every core. Progress is reported from the calling
// thread, so callbacks need no locking.

#include <chrono>
#include <cstddef>
#include <functional>

#include "runner/pool/spare_threads.h"
#include "runner/sweep/runs.h"

namespace satsim::runner {

// Runs job(k, threads_per_job, borrowing) for every k in [0, count), with the pool's error
// rule: the lowest-numbered failing job's exception is rethrown, whatever the thread count.
// A job passes `borrowing` on to its inner loop (PoolLoop::borrow), or ignores it.
// `progress` (may be empty) is called about every 200 ms, when a job ends and once at the
// end, with the time since `start`.
void run_sweep_jobs(std::size_t count, int threads,
                    const std::function<void(std::size_t, int, const Borrowing&)>& job,
                    const std::function<void(const SweepProgress&)>& progress,
                    std::chrono::steady_clock::time_point start);

}  // namespace satsim::runner
