#pragma once
// The Section 4.1 experiment: K independent learners per world, each trained for E
// learning epochs (a random open start cell, run to the goal), with a test trial from
// the start cell every `test_every` epochs using the algorithm's test policy.
//
// Determinism: learner k of world w draws from its own streams, seeded from the
// scenario's root seed and (w, k) only — not from the algorithm, so algorithms
// compared in one scenario meet the same worlds and seeds (paired comparisons) —
// and results are reduced in index order, so any thread count gives the same bytes.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "learner/algorithm.h"
#include "learner/tables.h"
#include "runner/pool/spare_threads.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::runner {

// What one learner did: a value per test point, and counters.
struct LearnerTrace {
  std::vector<double> path_length;      // steps of the test trial (the cap when it did not reach the goal)
  std::vector<double> collisions;       // collisions in the test trial
  std::vector<double> reached;          // 1 when the test trial reached the goal, else 0
  std::vector<double> exploration_set;  // mean exploration-set size over the learning steps since the
                                        // previous test (sampled: every 16th step)
  std::uint64_t env_steps = 0;          // learning and test steps
  std::uint64_t capped_epochs = 0;      // learning epochs stopped by learning_step_cap
};

// Runs one learner of `algorithm` in `world`. `tables_out`, when given, receives the
// learned tables.
LearnerTrace run_learner(learner::Algorithm algorithm, const grid::GridWorld& world,
                         const config::GridScenario& scenario, std::uint64_t learner_seed,
                         learner::Tables* tables_out = nullptr);

// A learning curve's row: one test point, statistics across learners.
struct CurvePoint {
  int epoch = 0;  // learning epochs completed before this test trial
  double path_length_mean = 0, path_length_sd = 0, path_length_ci95 = 0;
  double collisions_mean = 0, collisions_sd = 0, collisions_ci95 = 0;
  double reached_fraction = 0;
  double exploration_set_mean = 0;
};

struct WorldResult {
  int world = 0;
  int obstacles = 0;
  int shortest_path = 0;           // BFS moves from start to goal, ignoring slip
  std::vector<CurvePoint> curve;   // across this world's learners
  double steady_path_length = 0, steady_collisions = 0;
  int convergence_epoch = -1;      // -1: never within tolerance
};

struct AlgorithmResult {
  learner::Algorithm algorithm{};
  std::vector<CurvePoint> curve;   // across all learners of all worlds
  std::vector<WorldResult> worlds;
  double steady_path_length = 0, steady_collisions = 0;  // of the pooled curve
  // Half-widths of the 95 % t-intervals of those two means across learners: each learner's
  // own steady state (the mean of its last steady_points test points) is one sample.
  double steady_path_length_ci95 = 0, steady_collisions_ci95 = 0;
  double steady_reached_fraction = 0;
  double convergence_epoch_mean = -1;   // mean over worlds that converged; -1 when none did
  int worlds_converged = 0;
  std::uint64_t env_steps = 0;
  std::uint64_t capped_epochs = 0;
  std::uint64_t test_trials = 0;         // test trials of all learners of all worlds
  std::uint64_t capped_test_trials = 0;  // of which stopped by test_step_cap (they did not reach the goal)
  double wall_seconds = 0;
  std::vector<learner::Tables> tables;  // per scenario.tables: none, learner 0 of world 0, or all
};

struct GridCheckpoint;  // runner/gridworld/checkpoint.h
class LearnerEta;       // runner/gridworld/learner_eta.h

struct ExperimentOptions {
  int threads = 1;
  // Threads the learners may borrow beyond `threads` while a sweep's other workers have no
  // run left (runner/pool/spare_threads.h); none by default.
  Borrowing borrow;
  // Called from the coordinating thread with (learners finished, learners in all).
  std::function<void(std::size_t, std::size_t)> progress;
  // Told the learners' steps before each progress call, as run `eta_run` of it; none by default.
  LearnerEta* eta = nullptr;
  std::size_t eta_run = 0;
  // Checkpoints (runner/gridworld/checkpoint.h) into checkpoint_out/checkpoint/ at most every
  // checkpoint_every_s wall seconds (0: only on a stop); empty: none.
  std::filesystem::path checkpoint_out;
  double checkpoint_every_s = 0;
  const GridCheckpoint* resume = nullptr;  // continue from this checkpoint
};

// Builds the worlds of a scenario: the map, or `worlds` random worlds seeded from the root seed.
std::vector<grid::GridWorld> build_worlds(const config::GridScenario& scenario);

// Runs every algorithm of the scenario. Polls stop_requested() (core/stop_request.h) at
// every learning epoch of every learner: on a stop, every worker saves where it is, the
// checkpoint is written (when checkpoint_out is set) and StopRequested is thrown.
// Resumed or not, stopped or not, the results are the same bytes.
std::vector<AlgorithmResult> run_grid_experiment(const config::GridScenario& scenario,
                                                 const ExperimentOptions& options);

// Seed of learner k of world w (documented: outputs depend on it never changing).
std::uint64_t learner_seed(std::uint64_t root_seed, int world, int learner);

}  // namespace satsim::runner
