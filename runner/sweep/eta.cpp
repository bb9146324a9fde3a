#include "runner/sweep/eta.h"

#include <algorithm>

namespace satsim::runner {

SweepEta::SweepEta(std::vector<Run> runs, int threads)
    : runs_(std::move(runs)), states_(runs_.size()), threads_(std::max(1, threads)) {}

void SweepEta::start(std::size_t k, double now_s, int threads, std::size_t done) {
  std::lock_guard lock(mutex_);
  states_[k] = {done, now_s, std::max(1, threads)};
}

void SweepEta::report(std::size_t k, std::size_t done, double now_s) {
  std::lock_guard lock(mutex_);
  const Run& run = runs_[k];
  State& state = states_[k];
  const std::size_t total = run.algorithms.size() * run.learners_per_algorithm;
  done = std::min(done, total);
  if (done <= state.done || run.learners_per_algorithm == 0) return;
  // Charged to the algorithm of the last learner finished (reports come at least once per
  // learner, so a report rarely spans two algorithms).
  const learner::Algorithm a = run.algorithms[(done - 1) / run.learners_per_algorithm];
  Cost& c = costs_[a];
  c.seconds += (now_s - state.last_s) * state.threads;
  c.learners += done - state.done;
  state.done = done;
  state.last_s = now_s;
}

std::optional<double> SweepEta::cost_of(learner::Algorithm a) const {
  const auto it = costs_.find(a);
  if (it == costs_.end() || it->second.learners == 0) return std::nullopt;
  return it->second.seconds / static_cast<double>(it->second.learners);
}

std::optional<double> SweepEta::eta_s() const {
  std::lock_guard lock(mutex_);
  double sum = 0;
  int known = 0;
  for (const auto& [a, c] : costs_) {
    sum += c.seconds / static_cast<double>(c.learners);  // entries exist once a learner is counted
    ++known;
  }
  if (known == 0) return std::nullopt;
  const double mean = sum / known;
  double left_s = 0;  // thread-seconds
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const Run& run = runs_[k];
    for (std::size_t i = 0; i < run.algorithms.size(); ++i) {
      const std::size_t first = i * run.learners_per_algorithm;
      const std::size_t done_here =
          std::min(run.learners_per_algorithm, states_[k].done > first ? states_[k].done - first : 0);
      left_s += static_cast<double>(run.learners_per_algorithm - done_here) * cost_of(run.algorithms[i]).value_or(mean);
    }
  }
  return left_s / threads_;
}

}  // namespace satsim::runner
