#pragma once
// The ETA of a gridworld sweep, weighted by what each algorithm's learners have cost so
// far: softmax's learners may take five times what greedy's do, so counting learners alone
// misjudges a sweep that has an algorithm axis.
//
// Workers report, per run, how many of its learners are finished; a run trains its
// algorithms one after another, so the learners finished since the run's last report are
// of the algorithm their index falls in, and the time since that report (times the run's
// threads) is charged to that algorithm. An algorithm not measured yet is taken to cost the
// mean of those measured. The ETA is the cost of every learner left, over all workers'
// threads. Threads a run borrows at the sweep's end (runner/pool/spare_threads.h) are not
// charged, so its last learners look cheaper than they were: the ETA errs short only
// once few runs are left.

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "learner/algorithm.h"

namespace satsim::runner {

class SweepEta {
 public:
  struct Run {
    std::vector<learner::Algorithm> algorithms;  // in training order
    std::size_t learners_per_algorithm = 0;
  };
  // `runs`: the sweep's pending runs; `threads`: every worker's threads together.
  SweepEta(std::vector<Run> runs, int threads);

  // Run k started at `now_s` (seconds on one clock) on `threads` threads of its own, with
  // `done` learners already finished (a resumed run's checkpoint: not charged to this call's
  // time); it has `done` learners finished at a report.
  void start(std::size_t k, double now_s, int threads, std::size_t done = 0);
  void report(std::size_t k, std::size_t done, double now_s);

  // Seconds left; nullopt until some learner has been measured.
  std::optional<double> eta_s() const;

 private:
  struct Cost {
    double seconds = 0;
    std::size_t learners = 0;
  };
  struct State {
    std::size_t done = 0;
    double last_s = 0;
    int threads = 1;
  };
  std::optional<double> cost_of(learner::Algorithm a) const;
  std::vector<Run> runs_;
  std::vector<State> states_;
  std::map<learner::Algorithm, Cost> costs_;
  int threads_;
  mutable std::mutex mutex_;
};

}  // namespace satsim::runner
