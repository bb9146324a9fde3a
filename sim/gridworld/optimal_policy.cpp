#include "sim/gridworld/optimal_policy.h"

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/rng.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::grid {
namespace {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// The slip model as matrices: for each intended action a, the expected reward R(:, a) of a
// step and the transition matrix P_a over the non-terminal successors (entering the goal
// ends the epoch, so it carries no future). Rows of cells that are never entered are empty.
struct SlipModel {
  Eigen::MatrixXd reward;                        // cells x actions
  std::array<SparseRows, kNumActions> next;      // cells x cells each
  Eigen::VectorXd open;                          // 1 on open cells, 0 elsewhere
};

SlipModel slip_model(const GridWorld& det, double rc) {
  const auto n = static_cast<Eigen::Index>(det.num_states());
  Rng unused(0);  // rc = 1: step(s, d) is the deterministic move in direction d
  SlipModel m{Eigen::MatrixXd::Zero(n, kNumActions), {}, Eigen::VectorXd::Zero(n)};
  for (std::uint32_t s : det.open_cells()) m.open[s] = 1.0;
  for (std::uint32_t a = 0; a < kNumActions; ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    for (std::uint32_t s : det.open_cells()) {
      for (std::uint32_t d = 0; d < kNumActions; ++d) {
        const double p = d == a ? rc : (1.0 - rc) / 3.0;
        const GridStep r = det.step(s, d, unused);
        m.reward(s, a) += p * r.reward;
        if (!r.terminal) entries.emplace_back(s, r.next, p);  // a wall's stay-put repeats: summed
      }
    }
    m.next[a].resize(n, n);
    m.next[a].setFromTriplets(entries.begin(), entries.end());
  }
  return m;
}

}  // namespace

double optimal_policy_steps_to_goal(const GridMap& map, double rc, double gamma, int cap) {
  const GridWorld det(map, 1.0);
  const SlipModel m = slip_model(det, rc);
  const Eigen::Index n = m.reward.rows();
  // Value iteration, Q = R + gamma P_a V and V = max_a Q, to a change below 1e-12.
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd q(n, kNumActions);
  for (int sweep = 0; sweep < 100000; ++sweep) {
    for (std::uint32_t a = 0; a < kNumActions; ++a) q.col(a) = m.reward.col(a) + gamma * (m.next[a] * v);
    const Eigen::VectorXd best = q.rowwise().maxCoeff();
    const double change = (best - v).cwiseAbs().maxCoeff();
    v = best;
    if (change < 1e-12) break;
  }
  // The greedy policy (the first of equal actions) and its transition matrix P_pi.
  SparseRows policy_next(n, n);
  {
    std::vector<Eigen::Triplet<double>> entries;
    for (std::uint32_t s : det.open_cells()) {
      Eigen::Index a = 0;
      q.row(s).maxCoeff(&a);
      for (SparseRows::InnerIterator it(m.next[static_cast<std::size_t>(a)], s); it; ++it)
        entries.emplace_back(s, it.col(), it.value());
    }
    policy_next.setFromTriplets(entries.begin(), entries.end());
  }
  // E[min(steps, cap)]: cap sweeps of T = 1 + P_pi T on the open cells.
  Eigen::VectorXd steps = Eigen::VectorXd::Zero(n);
  for (int sweep = 0; sweep < cap; ++sweep) steps = m.open + policy_next * steps;
  return steps[map.start];
}

}  // namespace satsim::grid
