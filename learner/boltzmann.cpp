#include "learner/boltzmann.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace satsim::learner {
namespace {

struct GreedySplit {
  double v_max = 0.0;
  ActionMask greedy = 0;  // actions at v_max
  std::uint32_t m = 0;    // |greedy|
};

// The helpers below take a span of static extent where the caller knows the row length
// (the gridworld's 4 actions), so their loops have a known trip count and unroll; the
// arithmetic and its order are the same for either extent, so the results are too.
template <std::size_t Extent>
GreedySplit split_greedy(std::span<const double, Extent> values) {
  GreedySplit g;
  g.v_max = row_max(values);
  for (std::size_t a = 0; a < values.size(); ++a)  // branch-free: ties are data-dependent
    g.greedy |= static_cast<ActionMask>(values[a] == g.v_max) << a;
  g.m = set_size(g.greedy);
  return g;
}

// Maps a uniform u in [0, 1) to a member of `mask` uniformly.
ActionId pick_uniform(ActionMask mask, double u) {
  const std::uint32_t k = set_size(mask);
  const auto i = std::min(k - 1u, static_cast<std::uint32_t>(u * static_cast<double>(k)));
  return nth_member(mask, i);
}

// Picks an action of `weights` (zero outside the support) with target = u * sum(weights).
ActionId pick_weighted(const ActionValues& weights, std::size_t n, double target) {
  double cumulative = 0.0;
  std::size_t last = 0;
  for (std::size_t a = 0; a < n; ++a) {
    if (weights[a] <= 0.0) continue;
    cumulative += weights[a];
    last = a;
    if (target < cumulative) return static_cast<ActionId>(a);
  }
  return static_cast<ActionId>(last);  // rounding left target at the very top
}

// The solved inverse temperature and, for the non-greedy actions, weights proportional
// to exp(-beta d_j) at that beta (0 for greedy actions), so sampling needs no more exp().
struct BetaSolution {
  double beta = 0.0;
  ActionValues weights{};
};

// exp(-x) for x >= 0, skipping the two values libm would spend a call on: x = 0 (the
// action nearest the maximum, always one term of the sum) and x past exp's underflow, where
// libm takes its slow error-reporting path. Both give exactly what std::exp(-x) gives, so the
// solve's bits do not change; they save about a third of its exp() calls.
inline double shifted_weight(double x) {
  constexpr double kUnderflowsToZero = 746.0;  // exp(-746) < half the smallest subnormal
  if (x == 0.0) return 1.0;
  if (x > kUnderflowsToZero) return 0.0;
  return std::exp(-x);
}

// log_target = log(m (1 - p) / p) and log_count = log(n - m), from GreedySoftmax's tables.
template <std::size_t Extent>
BetaSolution solve_beta(std::span<const double, Extent> values, const GreedySplit& g, double p, double log_target,
                        double log_count) {
  BetaSolution out;
  const std::size_t n = values.size();
  if (p >= 1.0) {
    out.beta = std::numeric_limits<double>::infinity();
    return out;
  }
  if (g.m == n || p * static_cast<double>(n) <= static_cast<double>(g.m)) return out;  // uniform
  double d_min = std::numeric_limits<double>::infinity(), d_max = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    if (contains(g.greedy, static_cast<ActionId>(a))) continue;
    d_min = std::min(d_min, g.v_max - values[a]);
    d_max = std::max(d_max, g.v_max - values[a]);
  }
  // Start at the larger of two lower bounds of the root (the sum is at least its largest
  // term, and at least k times its smallest), so Newton starts left of it and stays there.
  double beta = std::max({0.0, -log_target / d_min, (log_count - log_target) / d_max});
  for (int iteration = 0; iteration < 64; ++iteration) {
    // f(beta) = log sum_j exp(-beta d_j) - log_target, with the sum shifted by d_min.
    double sum = 0.0, weighted_d = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
      if (contains(g.greedy, static_cast<ActionId>(a))) continue;
      const double d = g.v_max - values[a];
      sum += out.weights[a] = shifted_weight(beta * (d - d_min));
      weighted_d += out.weights[a] * d;
    }
    const double f = -beta * d_min + std::log(sum) - log_target;
    if (std::abs(f) <= 1e-14) break;
    beta += f * sum / weighted_d;  // Newton: f'(beta) = -weighted mean of d
  }
  out.beta = beta;
  return out;
}

}  // namespace

ActionValues boltzmann_probabilities(std::span<const double> values, double temperature) {
  const GreedySplit g = split_greedy(values);
  ActionValues p{};
  double sum = 0.0;
  for (std::size_t a = 0; a < values.size(); ++a) sum += p[a] = std::exp((values[a] - g.v_max) / temperature);
  for (std::size_t a = 0; a < values.size(); ++a) p[a] /= sum;
  return p;
}

ActionId sample_boltzmann(std::span<const double> values, double temperature, Rng& rng) {
  const double u = rng.uniform01();
  const double v_max = row_max(values);
  ActionValues w{};
  double sum = 0.0;
  for (std::size_t a = 0; a < values.size(); ++a) sum += w[a] = std::exp((values[a] - v_max) / temperature);
  return pick_weighted(w, values.size(), u * sum);
}

GreedySoftmax::GreedySoftmax(double greedy_probability) : p_(greedy_probability) {
  for (std::uint32_t i = 1; i <= kMaxActions; ++i) {
    log_target_[i] = std::log(static_cast<double>(i) * (1.0 - p_) / p_);
    log_count_[i] = std::log(static_cast<double>(i));
  }
}

double GreedySoftmax::inverse_temperature(std::span<const double> values) const {
  const GreedySplit g = split_greedy(values);
  return solve_beta(values, g, p_, log_target_[g.m], log_count_[values.size() - g.m]).beta;
}

ActionValues GreedySoftmax::probabilities(std::span<const double> values) const {
  const GreedySplit g = split_greedy(values);
  const std::size_t n = values.size();
  const double beta = solve_beta(values, g, p_, log_target_[g.m], log_count_[n - g.m]).beta;
  ActionValues p{};
  if (beta == 0.0) {
    for (std::size_t a = 0; a < n; ++a) p[a] = 1.0 / static_cast<double>(n);
  } else if (std::isinf(beta)) {
    for (std::size_t a = 0; a < n; ++a)
      p[a] = contains(g.greedy, static_cast<ActionId>(a)) ? 1.0 / static_cast<double>(g.m) : 0.0;
  } else {
    double sum = 0.0;
    for (std::size_t a = 0; a < n; ++a) sum += p[a] = std::exp(-beta * (g.v_max - values[a]));
    for (std::size_t a = 0; a < n; ++a) p[a] /= sum;
  }
  return p;
}

namespace {

template <std::size_t Extent>
ActionId sample_greedy_softmax(std::span<const double, Extent> values, double p,
                               const std::array<double, kMaxActions + 1>& log_target,
                               const std::array<double, kMaxActions + 1>& log_count, Rng& rng) {
  const double u = rng.uniform01();
  const GreedySplit g = split_greedy(values);
  const std::size_t n = values.size();
  if (g.m == n || p * static_cast<double>(n) <= static_cast<double>(g.m))
    return pick_uniform(all_actions(static_cast<std::uint32_t>(n)), u);
  if (u < p || p >= 1.0)  // one greedy action (the common case) needs no u / p
    return g.m == 1 ? nth_member(g.greedy, 0) : pick_uniform(g.greedy, u / p);
  const ActionMask others = all_actions(static_cast<std::uint32_t>(n)) & ~g.greedy;
  if (set_size(others) == 1) return nth_member(others, 0);  // the only non-greedy action: no temperature needed
  const BetaSolution solution = solve_beta(values, g, p, log_target[g.m], log_count[n - g.m]);
  double sum = 0.0;
  for (std::size_t a = 0; a < n; ++a) sum += solution.weights[a];
  return pick_weighted(solution.weights, values.size(), (u - p) / (1.0 - p) * sum);
}

}  // namespace

ActionId GreedySoftmax::sample(std::span<const double> values, Rng& rng) const {
  if (values.size() == 4)  // the gridworld's row: a third of the step was loop control
    return sample_greedy_softmax(std::span<const double, 4>(values.data(), 4), p_, log_target_, log_count_, rng);
  return sample_greedy_softmax(values, p_, log_target_, log_count_, rng);
}

std::uint32_t count_at_least(const ActionValues& probabilities, std::uint32_t num_actions, double threshold) {
  std::uint32_t count = 0;
  for (std::uint32_t a = 0; a < num_actions; ++a) count += probabilities[a] >= threshold ? 1u : 0u;
  return count;
}

}  // namespace satsim::learner
