#pragma once
// What a gridworld checkpoint holds (runner/checkpoint/file.h is the file around it).
//
// Learners are independent, so each one's saved state is a valid place to continue on
// its own: a checkpoint needs no global cut, only per learner either nothing (start it
// again), where it stopped at an epoch boundary, or its finished trace. Where it stopped
// is everything its next epoch reads: the tables, the epoch (alpha_t and H_t follow from
// it, learner/gain_loss_update.h), the learning and test Rng states, the exploration-set
// sample sums since the last test point and the trace so far. Learners keep no other
// state (SatisficingLearner's set cache is pure memoisation and is reset by tables()).

#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "learner/tables.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {

// One learner stopped between two learning epochs.
struct LearnerProgress {
  int epochs_done = 0;                 // learning epochs completed; the next is this one
  Rng::State learn_rng{}, test_rng{};
  std::uint64_t set_sum = 0, set_steps = 0;  // exploration-set samples since the last test point
  LearnerTrace trace;                  // test points and counters so far
  learner::Tables tables;              // finished: only when the run keeps this learner's tables
};

struct LearnerSlot {
  enum class Status : std::uint8_t { NotStarted = 0, InProgress = 1, Finished = 2 };
  Status status = Status::NotStarted;
  LearnerProgress progress;  // InProgress: where it stopped; Finished: its trace (and tables)
};

struct GridCheckpoint {
  struct Algorithm {
    double wall_seconds = 0;          // spent on it before the stop (timing only)
    std::vector<LearnerSlot> learners;  // worlds x learners, in run order
  };
  std::vector<Algorithm> algorithms;  // the algorithms started so far, in scenario order
};

std::string encode_grid_checkpoint(const GridCheckpoint& c);

// What a checkpoint of a scenario must look like: every decoded value is checked against it.
struct GridCheckpointShape {
  std::vector<learner::TableKind> kinds;  // per algorithm of the scenario, in order
  std::size_t learners = 0;               // worlds x experiment.learners
  std::uint32_t states = 0;               // cells of a world: every table has this many states
  int epochs = 0, test_every = 1;         // epochs_done is in [0, epochs]; a trace has epochs_done / test_every points
  int test_step_cap = 0;                  // a test trial's steps and collisions are at most this
};
GridCheckpointShape grid_checkpoint_shape(const config::GridScenario& s);

// Throws InputError naming `file` when the payload is damaged or does not fit `shape`:
// counts, epochs, trace lengths and values, table kinds and sizes.
GridCheckpoint decode_grid_checkpoint(const std::string& payload, const std::string& file,
                                      const GridCheckpointShape& shape);

// Learners finished and saved mid-way over the algorithms of a checkpoint (for messages),
// and the environment steps they had taken: what a resumed run does not take again.
struct GridCheckpointCounts {
  std::size_t finished = 0, in_progress = 0;
  std::uint64_t env_steps = 0;
};
GridCheckpointCounts count_learners(const GridCheckpoint& c);

}  // namespace satsim::runner
