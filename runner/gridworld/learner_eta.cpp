#include "runner/gridworld/learner_eta.h"

#include <algorithm>
#include <chrono>

namespace satsim::runner {

using learner::Algorithm;

LearnerEta::LearnerEta(std::vector<Run> runs, int threads)
    : runs_(std::move(runs)), states_(runs_.size()), threads_(std::max(1, threads)) {
  for (std::size_t k = 0; k < runs_.size(); ++k) states_[k].steps_per_learner.resize(runs_[k].algorithms.size());
}

double LearnerEta::now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void LearnerEta::start(std::size_t k, double now_s, int threads) {
  std::lock_guard lock(mutex_);
  RunState& st = states_[k];
  st.started = true;
  st.threads = std::max(1, threads);
  st.last_s = now_s;
}

void LearnerEta::report(std::size_t k, std::size_t algorithm, const LearnerCounts& counts, double now_s) {
  std::lock_guard lock(mutex_);
  const Run& run = runs_[k];
  RunState& st = states_[k];
  if (!st.started || algorithm >= run.algorithms.size() || algorithm < st.algorithm) return;
  if (algorithm != st.algorithm) {  // a new algorithm counts its steps from 0
    st.algorithm = algorithm;
    st.last_taken = 0;
  }
  // Every interval is charged, with the steps taken in it: the rate is of steps, so
  // intervals in which no learner finished count as much as the others.
  Rate& rate = rates_[run.algorithms[algorithm]];
  rate.thread_s += std::max(0.0, now_s - st.last_s) * st.threads;
  rate.steps += counts.steps_taken - std::min(counts.steps_taken, st.last_taken);
  st.last_s = now_s;
  st.last_taken = std::max(st.last_taken, counts.steps_taken);
  st.finished = counts.finished;
  if (counts.finished > 0)
    st.steps_per_learner[algorithm] = static_cast<double>(counts.steps) / static_cast<double>(counts.finished);
}

std::optional<double> LearnerEta::fallback_steps(Algorithm a) const {
  double same = 0, any = 0;
  int same_n = 0, any_n = 0;
  for (std::size_t k = 0; k < runs_.size(); ++k)
    for (std::size_t g = 0; g < runs_[k].algorithms.size(); ++g)
      if (const auto& m = states_[k].steps_per_learner[g]) {
        any += *m;
        ++any_n;
        if (runs_[k].algorithms[g] == a) {
          same += *m;
          ++same_n;
        }
      }
  if (same_n > 0) return same / same_n;
  if (any_n > 0) return any / any_n;
  return std::nullopt;
}

std::optional<double> LearnerEta::eta_s() const {
  std::lock_guard lock(mutex_);
  Rate all;
  for (const auto& [a, r] : rates_) {
    all.thread_s += r.thread_s;
    all.steps += r.steps;
  }
  if (all.thread_s <= 0 || all.steps == 0) return std::nullopt;
  const auto steps_per_thread_s = [&](Algorithm a) {
    const auto it = rates_.find(a);
    const Rate& r = it != rates_.end() && it->second.thread_s > 0 && it->second.steps > 0 ? it->second : all;
    return static_cast<double>(r.steps) / r.thread_s;
  };
  double left_s = 0;  // thread-seconds
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const Run& run = runs_[k];
    const RunState& st = states_[k];
    for (std::size_t g = st.algorithm; g < run.algorithms.size(); ++g) {
      const Algorithm a = run.algorithms[g];
      const std::optional<double> per_learner = st.steps_per_learner[g] ? st.steps_per_learner[g] : fallback_steps(a);
      if (!per_learner) return std::nullopt;
      const std::size_t finished = st.started && g == st.algorithm ? std::min(st.finished, run.learners_per_algorithm) : 0;
      const double steps_left = static_cast<double>(run.learners_per_algorithm - finished) * *per_learner;
      left_s += steps_left / steps_per_thread_s(a);
    }
  }
  return left_s / threads_;
}

}  // namespace satsim::runner
