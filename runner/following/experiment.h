#pragma once
// Section 5.2: testing the learned pedal, and a whole car-following run (train, test or
// both, per the scenario's phases).
//
// Test policy: per state, "no force" (action 0) when it is strongly satisficing, else the
// satisficing action of maximal acceptability (learner/policy.h,
// preferred_or_most_acceptable_policy); computed once from the tables, so testing draws no
// learner randomness. The passive segment never pushes.
//
// Subjects: population members 1..N (member 0 is the trainer and never a subject). Each
// drives a haptic and a passive segment in an order drawn from its own stream
// (derive_named_seed(root, "order", i)); the segments' models and seeds are in
// runner/following/env.h. Each segment is a loop of the gridworld's shape: reset, then per
// decision action = policy(state) (the passive pedal: no force), env.step(action). Subjects
// run on worker threads and are reduced in index order: any thread count gives the same bytes.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "learner/policy.h"
#include "learner/table_io.h"
#include "runner/following/metrics.h"
#include "runner/following/training.h"
#include "runner/pool/spare_threads.h"
#include "runner/stats/wilcoxon.h"
#include "sim/car/population.h"

namespace satsim::runner {

// The pedal's action "no force": the passive pedal's only action, and the one the Section
// 5.2 rule prefers.
inline constexpr learner::ActionId kNoForce = 0;

struct SubjectResult {
  car::DriverProfile profile;
  bool haptic_first = false;
  SegmentMetrics haptic, passive;
  std::string haptic_log, passive_log;  // empty unless output.segment_logs
};

SubjectResult run_subject(const config::FollowingScenario& s, const car::DriverProfile& subject,
                          const learner::StatePolicy& policy);

struct FollowingResult {
  std::optional<TrainingResult> training;       // absent when a policy file was tested
  learner::TableFileHeader table_header;        // of the tables trained or loaded
  learner::Tables tables;
  learner::StatePolicy policy;                  // the Section 5.2 rule on `tables`, 81 states
  std::vector<car::DriverProfile> population;   // trainer + subjects
  std::vector<SubjectResult> subjects;          // empty for phases.run = "train"
  WilcoxonResult wilcoxon;                      // passive vs haptic danger fractions
  double train_wall_seconds = 0.0;
  double test_wall_seconds = 0.0;
  double wall_seconds = 0.0;
};

struct FollowingCheckpoint;  // runner/following/checkpoint.h

struct FollowingOptions {
  int threads = 1;
  // Threads the test subjects may borrow beyond `threads` while a sweep's other workers have
  // no run left (runner/pool/spare_threads.h); none by default.
  Borrowing borrow;
  std::function<void(std::size_t, std::size_t)> progress;  // (subjects done, subjects), coordinating thread
  // Checkpoints (runner/following/checkpoint.h) into checkpoint_out/checkpoint/, at the first
  // boundary after checkpoint_every_s wall seconds (0: only on a stop); empty: none.
  std::filesystem::path checkpoint_out;
  double checkpoint_every_s = 0;
  const FollowingCheckpoint* resume = nullptr;  // continue from this checkpoint
};

// Runs the scenario's phases. Polls stop_requested() (core/stop_request.h) at every
// decision and between subjects; on a stop the checkpoint is written (when
// checkpoint_out is set) and StopRequested is thrown. A policy file (phases.policy) must hold satisficing G/L
// tables of 81 states and 3 actions (InputError naming the file otherwise).
FollowingResult run_following(const config::FollowingScenario& s, const FollowingOptions& options);

// The drawn population of a scenario: subjects + 1 drivers.
std::vector<car::DriverProfile> following_population(const config::FollowingScenario& s);

}  // namespace satsim::runner
