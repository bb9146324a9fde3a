#include "sim/gridworld/optimal_policy.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "core/rng.h"

namespace satsim::grid {
namespace {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// The slip model as matrices: for each intended action a, the expected reward R(:, a) and
// collisions B(:, a) of a step and the transition matrix P_a over the non-terminal
// successors (entering the goal ends the trial, so it carries no future). Rows of cells
// that are never entered (obstacles, the goal) are empty.
struct SlipModel {
  Eigen::MatrixXd reward;                    // cells x actions
  Eigen::MatrixXd bumps;                     // cells x actions
  std::array<SparseRows, kNumActions> next;  // cells x cells each
  Eigen::VectorXd open;                      // 1 on open cells, 0 elsewhere
};

SlipModel slip_model(const GridWorld& world) {
  const GridWorld det(world.map(), 1.0, world.rewards());  // step(s, d) is the move in direction d
  const auto n = static_cast<Eigen::Index>(det.num_states());
  const double rc = world.rc();
  Rng unused(0);
  SlipModel m{Eigen::MatrixXd::Zero(n, kNumActions), Eigen::MatrixXd::Zero(n, kNumActions), {},
              Eigen::VectorXd::Zero(n)};
  for (std::uint32_t s : det.open_cells()) m.open[s] = 1.0;
  for (std::uint32_t a = 0; a < kNumActions; ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    for (std::uint32_t s : det.open_cells()) {
      for (std::uint32_t d = 0; d < kNumActions; ++d) {
        const double p = d == a ? rc : (1.0 - rc) / 3.0;
        const GridStep r = det.step(s, d, unused);
        m.reward(s, a) += p * r.reward;
        m.bumps(s, a) += p * (r.collided ? 1.0 : 0.0);
        if (!r.terminal) entries.emplace_back(s, r.next, p);  // a wall's stay-put repeats: summed
      }
    }
    m.next[a].resize(n, n);
    m.next[a].setFromTriplets(entries.begin(), entries.end());
  }
  return m;
}

// Value iteration, Q = G + discount P_a V and V = max_a Q, to a change below 1e-12; the
// greedy policy (the first of equal actions) on each open cell, or nullopt if it has not
// settled within kMaxValueSweeps sweeps.
std::optional<std::vector<Eigen::Index>> greedy_policy(const SlipModel& m, const Eigen::MatrixXd& gain,
                                                       double discount) {
  const Eigen::Index n = gain.rows();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd q(n, kNumActions);
  bool settled = false;
  for (int sweep = 0; sweep < kMaxValueSweeps && !settled; ++sweep) {
    for (std::uint32_t a = 0; a < kNumActions; ++a) q.col(a) = gain.col(a) + discount * (m.next[a] * v);
    const Eigen::VectorXd best = q.rowwise().maxCoeff();
    settled = (best - v).cwiseAbs().maxCoeff() < 1e-12;
    v = best;
  }
  if (!settled) return std::nullopt;
  std::vector<Eigen::Index> policy(static_cast<std::size_t>(n), 0);
  for (Eigen::Index s = 0; s < n; ++s) q.row(s).maxCoeff(&policy[static_cast<std::size_t>(s)]);
  return policy;
}

// Steps and collisions of `policy` from the start: T = 1 + P_pi T and C = b_pi + P_pi C on
// the open cells, solved exactly.
PolicyOutcome evaluate(const SlipModel& m, const GridWorld& world, const std::vector<Eigen::Index>& policy) {
  const Eigen::Index n = m.open.size();
  Eigen::VectorXd bumps = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index s = 0; s < n; ++s) entries.emplace_back(s, s, 1.0);
  for (std::uint32_t s : world.open_cells()) {
    const auto a = static_cast<std::size_t>(policy[s]);
    bumps[s] = m.bumps(s, static_cast<Eigen::Index>(a));
    for (SparseRows::InnerIterator it(m.next[a], s); it; ++it) entries.emplace_back(s, it.col(), -it.value());
  }
  Eigen::SparseMatrix<double> system(n, n);  // I - P_pi
  system.setFromTriplets(entries.begin(), entries.end());
  constexpr double kNever = std::numeric_limits<double>::infinity();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(system);
  if (lu.info() != Eigen::Success) return {kNever, kNever};  // some cells never leave: no goal
  const Eigen::VectorXd steps = lu.solve(m.open);
  const Eigen::VectorXd collisions = lu.solve(bumps);
  const double t = steps[world.start_state()], c = collisions[world.start_state()];
  if (!std::isfinite(t) || !std::isfinite(c) || t < 0) return {kNever, kNever};
  return {t, c};
}

}  // namespace

std::optional<PolicyOutcome> optimal_policy_outcome(const GridWorld& world, double gamma) {
  if (world.num_states() > kMaxSolvedCells) return std::nullopt;
  const SlipModel m = slip_model(world);
  const auto policy = greedy_policy(m, m.reward, gamma);
  if (!policy) return std::nullopt;
  return evaluate(m, world, *policy);
}

std::optional<PolicyOutcome> fewest_collision_outcome(const GridWorld& world) {
  if (world.num_states() > kMaxSolvedCells) return std::nullopt;
  const SlipModel m = slip_model(world);
  constexpr double kStepCost = 1e-4;  // in collisions: makes every policy that never arrives infinitely dear
  const Eigen::MatrixXd cost = m.bumps + kStepCost * m.open.replicate(1, kNumActions);
  const auto policy = greedy_policy(m, -cost, 1.0);
  if (!policy) return std::nullopt;
  return evaluate(m, world, *policy);
}

}  // namespace satsim::grid
