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
  g.v_max = values[0];
  for (double v : values) g.v_max = std::max(g.v_max, v);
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

template <std::size_t Extent>
BetaSolution solve_beta(std::span<const double, Extent> values, const GreedySplit& g, double p) {
  BetaSolution out;
  const std::size_t n = values.size();
  if (p >= 1.0) {
    out.beta = std::numeric_limits<double>::infinity();
    return out;
  }
  if (g.m == n || p * static_cast<double>(n) <= static_cast<double>(g.m)) return out;  // uniform
  const double log_target = std::log(static_cast<double>(g.m) * (1.0 - p) / p);
  double d_min = std::numeric_limits<double>::infinity(), d_max = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    if (contains(g.greedy, static_cast<ActionId>(a))) continue;
    d_min = std::min(d_min, g.v_max - values[a]);
    d_max = std::max(d_max, g.v_max - values[a]);
  }
  // Start at the larger of two lower bounds of the root (the sum is at least its largest
  // term, and at least k times its smallest), so Newton starts left of it and stays there.
  const double k = static_cast<double>(n - g.m);
  double beta = std::max({0.0, -log_target / d_min, (std::log(k) - log_target) / d_max});
  for (int iteration = 0; iteration < 64; ++iteration) {
    // f(beta) = log sum_j exp(-beta d_j) - log_target, with the sum shifted by d_min.
    double sum = 0.0, weighted_d = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
      if (contains(g.greedy, static_cast<ActionId>(a))) continue;
      const double d = g.v_max - values[a];
      sum += out.weights[a] = std::exp(-beta * (d - d_min));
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

double greedy_inverse_temperature(std::span<const double> values, double greedy_probability) {
  return solve_beta(values, split_greedy(values), greedy_probability).beta;
}

ActionValues greedy_softmax_probabilities(std::span<const double> values, double greedy_probability) {
  const GreedySplit g = split_greedy(values);
  const std::size_t n = values.size();
  const double beta = solve_beta(values, g, greedy_probability).beta;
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

ActionId sample_boltzmann(std::span<const double> values, double temperature, Rng& rng) {
  const double u = rng.uniform01();
  double v_max = values[0];
  for (double v : values) v_max = std::max(v_max, v);
  ActionValues w{};
  double sum = 0.0;
  for (std::size_t a = 0; a < values.size(); ++a) sum += w[a] = std::exp((values[a] - v_max) / temperature);
  return pick_weighted(w, values.size(), u * sum);
}

namespace {

template <std::size_t Extent>
ActionId sample_greedy_softmax_of(std::span<const double, Extent> values, double greedy_probability, Rng& rng) {
  const double u = rng.uniform01();
  const GreedySplit g = split_greedy(values);
  const std::size_t n = values.size();
  const double p = greedy_probability;
  if (g.m == n || p * static_cast<double>(n) <= static_cast<double>(g.m))
    return pick_uniform(all_actions(static_cast<std::uint32_t>(n)), u);
  if (u < p || p >= 1.0) return pick_uniform(g.greedy, u / p);
  const BetaSolution solution = solve_beta(values, g, p);
  double sum = 0.0;
  for (std::size_t a = 0; a < n; ++a) sum += solution.weights[a];
  return pick_weighted(solution.weights, values.size(), (u - p) / (1.0 - p) * sum);
}

}  // namespace

ActionId sample_greedy_softmax(std::span<const double> values, double greedy_probability, Rng& rng) {
  if (values.size() == 4)  // the gridworld's row: a third of the step was loop control
    return sample_greedy_softmax_of(std::span<const double, 4>(values.data(), 4), greedy_probability, rng);
  return sample_greedy_softmax_of(values, greedy_probability, rng);
}

std::uint32_t count_at_least(const ActionValues& probabilities, std::uint32_t num_actions, double threshold) {
  std::uint32_t count = 0;
  for (std::uint32_t a = 0; a < num_actions; ++a) count += probabilities[a] >= threshold ? 1u : 0u;
  return count;
}

}  // namespace satsim::learner
