#include "sim/gridworld/optimal_policy.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::grid {

double optimal_policy_steps_to_goal(const GridMap& map, double rc, double gamma, int cap) {
  const GridWorld det(map, 1.0);  // rc = 1: step(s, d) is the deterministic move in direction d
  Rng unused(0);
  const std::uint32_t n = det.num_states();
  const auto p = [&](std::uint32_t a, std::uint32_t d) { return d == a ? rc : (1.0 - rc) / 3.0; };
  std::vector<double> v(n, 0.0);
  const auto q = [&](std::uint32_t s, std::uint32_t a) {
    double sum = 0.0;
    for (std::uint32_t d = 0; d < kNumActions; ++d) {
      const GridStep r = det.step(s, d, unused);
      sum += p(a, d) * (r.reward + (r.terminal ? 0.0 : gamma * v[r.next]));
    }
    return sum;
  };
  for (int sweep = 0; sweep < 100000; ++sweep) {
    double change = 0.0;
    for (std::uint32_t s : det.open_cells()) {
      double best = q(s, 0);
      for (std::uint32_t a = 1; a < kNumActions; ++a) best = std::max(best, q(s, a));
      change = std::max(change, std::abs(best - v[s]));
      v[s] = best;
    }
    if (change < 1e-12) break;
  }
  std::vector<std::uint32_t> policy(n, 0);
  for (std::uint32_t s : det.open_cells())
    for (std::uint32_t a = 1; a < kNumActions; ++a)
      if (q(s, a) > q(s, policy[s])) policy[s] = a;
  std::vector<double> steps(n, 0.0);
  for (int sweep = 0; sweep < cap; ++sweep) {
    std::vector<double> next(n, 0.0);
    for (std::uint32_t s : det.open_cells()) {
      double t = 1.0;
      for (std::uint32_t d = 0; d < kNumActions; ++d) {
        const GridStep r = det.step(s, d, unused);
        if (!r.terminal) t += p(policy[s], d) * steps[r.next];
      }
      next[s] = t;
    }
    steps.swap(next);
  }
  return steps[map.start];
}

}  // namespace satsim::grid
