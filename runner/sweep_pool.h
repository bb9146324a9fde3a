#pragma once
// The worker pool under a sweep: `count` independent jobs taken in order by
// min(threads, count) workers, each job given threads / workers threads of its own.
// Progress is reported from the calling thread, so callbacks need no locking.

#include <chrono>
#include <cstddef>
#include <functional>

#include "runner/sweep_execution.h"

namespace satsim::runner {

// Runs job(k, threads_per_job) for every k in [0, count). When jobs throw, the exception
// of the lowest-numbered one is rethrown here, whatever the thread count: jobs below it
// still run to their end, jobs above it are skipped (runner/first_failure.h). `progress`
// (may be empty) is called about every 200 ms and once at the end, with the time since `start`.
void run_sweep_jobs(std::size_t count, int threads, const std::function<void(std::size_t, int)>& job,
                    const std::function<void(const SweepProgress&)>& progress,
                    std::chrono::steady_clock::time_point start);

}  // namespace satsim::runner
