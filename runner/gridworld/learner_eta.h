#pragma once
// The ETA of gridworld learners: of one run (`satsim run`) or of a sweep's runs, each
// training its algorithms one after another.
//
// A learner's cost is its environment steps, and on the paper's protocol those are
// heavy-tailed: most learners of a run take a few million, a few a thousand times more.
// So the ETA counts steps, not learners:
// - the steps each learner not finished is taken to cost: every step its run's learners
//   of that algorithm have taken, finished or not (a resumed run's checkpoint among them),
//   over the number finished. Steps of learners still running count as cost of the
//   finished ones: while a long learner runs, its steps raise the estimate instead of
//   leaving it at the short learners that finished first. A resumed run has its whole
//   history at once, where a count of learners finished since the resume has a handful;
// - the rate: environment steps per thread-second per algorithm, measured on every step
//   taken in this process (running learners publish theirs as they go), so it needs no
//   learner to finish (an algorithm's step costs the same in every run; satisficing's is
//   dearer than greedy's).
// An algorithm with none finished in a run is taken to cost what it costs in the other
// runs, else the mean of every measured one; one with no rate yet goes at the mean rate.
// In a fresh run of one algorithm this is the wall time so far per learner finished; it
// is still an estimate from the learners finished so far, and early in a run, with few
// finished, it can be several times out.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "learner/algorithm.h"

namespace satsim::runner {

// What an algorithm's learners of one run have done (LearnerBoard::counts).
struct LearnerCounts {
  std::size_t finished = 0;
  std::uint64_t steps = 0;        // by all of them, finished or not, a checkpoint's included
  std::uint64_t steps_taken = 0;  // of those, in this process: what the rate is measured on
};

class LearnerEta {
 public:
  struct Run {
    std::vector<learner::Algorithm> algorithms;  // in training order
    std::size_t learners_per_algorithm = 0;
  };
  // `runs`: the runs to be timed; `threads`: every worker's threads together.
  LearnerEta(std::vector<Run> runs, int threads);

  // Seconds on the steady clock: the one clock every caller's `now_s` is read on.
  static double now_s();

  // Run k started at `now_s` on `threads` threads of its own.
  void start(std::size_t k, double now_s, int threads);
  // Run k trains its algorithm `algorithm` (an index into its algorithms), whose learners
  // stand at `counts`.
  void report(std::size_t k, std::size_t algorithm, const LearnerCounts& counts, double now_s);

  // Seconds left; nullopt until some learner has finished and some step has been timed.
  std::optional<double> eta_s() const;

 private:
  struct RunState {
    bool started = false;
    int threads = 1;
    double last_s = 0;
    std::size_t algorithm = 0;        // the one training
    std::uint64_t last_taken = 0;     // its counts.steps_taken at the last report
    std::size_t finished = 0;         // its learners finished at the last report
    std::vector<std::optional<double>> steps_per_learner;  // per algorithm: steps over learners finished
  };
  struct Rate {
    double thread_s = 0;
    std::uint64_t steps = 0;
  };
  std::optional<double> fallback_steps(learner::Algorithm a) const;
  std::vector<Run> runs_;
  std::vector<RunState> states_;
  std::map<learner::Algorithm, Rate> rates_;
  int threads_;
  mutable std::mutex mutex_;
};

}  // namespace satsim::runner
