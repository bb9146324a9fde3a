#pragma once
// Boltzmann (softmax) action selection over one state's values, in two forms:
//
// - Fixed temperature tau: P(a) = exp((v_a - v_max)/tau) / sum_b exp((v_b - v_max)/tau).
// - Greedy-probability softmax (the paper's "Softmax with a probability of exploiting ...
//   set to 0.925", Section 4.2): a Boltzmann distribution whose temperature is solved per
//   state so that the greedy actions (all actions at the maximal value, sharing it equally)
//   get total probability p. Non-greedy actions keep the Boltzmann ranking: the closer to
//   the maximum, the likelier. With m greedy actions out of n the target is reachable only
//   when p > m/n; otherwise (including all values equal) the distribution is uniform, the
//   tau -> infinity limit. p = 1 is greedy with a uniform tie-break (tau -> 0).
//
// The inverse temperature beta = 1/tau solves log sum_{j non-greedy} exp(-beta d_j) =
// log(m (1-p) / p), d_j = v_max - v_j > 0. The left side is convex and decreasing in beta
// (a log-sum-exp of linear functions), so Newton's method from beta = 0 climbs to the root
// monotonically, without overshoot, in a few steps.

#include <array>
#include <span>

#include "core/rng.h"
#include "learner/types.h"

namespace satsim::learner {

// Fixed-temperature probabilities; temperature > 0.
ActionValues boltzmann_probabilities(std::span<const double> values, double temperature);

// One draw from boltzmann_probabilities, using exactly one rng.uniform01().
ActionId sample_boltzmann(std::span<const double> values, double temperature, Rng& rng);

// The greedy-probability softmax described above for one greedy probability p. It holds
// the logarithms the temperature solve needs that depend only on p and on how many actions
// are greedy, so a learner's step computes them once per run rather than per solve.
class GreedySoftmax {
 public:
  explicit GreedySoftmax(double greedy_probability);

  // beta with which the greedy actions' total Boltzmann probability is p; 0 when the
  // distribution is uniform (p <= m/n), +infinity when p = 1.
  double inverse_temperature(std::span<const double> values) const;

  ActionValues probabilities(std::span<const double> values) const;

  // One draw from probabilities(values), using exactly one rng.uniform01(). The
  // temperature is solved only when the draw falls outside the greedy share (1 - p of the
  // time) and more than one action is not greedy, which keeps the common step cheap.
  ActionId sample(std::span<const double> values, Rng& rng) const;

 private:
  double p_;
  // log(m (1 - p) / p) for m greedy actions and log(k) for k non-greedy ones, 1 <= m, k <= kMaxActions.
  std::array<double, kMaxActions + 1> log_target_{}, log_count_{};
};

// Number of actions with probability >= threshold (the "exploration set size" of a
// stochastic policy; the learners use threshold 0.01).
std::uint32_t count_at_least(const ActionValues& probabilities, std::uint32_t num_actions, double threshold);

}  // namespace satsim::learner
