#pragma once
// Replays one test trial of a trained learner, for pictures: the same trial the
// experiment runs every `test_every` epochs (from the start cell, with the
// algorithm's test policy, capped at test_step_cap), but from saved tables and
// with a seed of the caller's choosing, recording every cell visited.

#include <cstdint>
#include <utility>
#include <vector>

#include "learner/algorithm.h"
#include "learner/learner_params.h"
#include "learner/tables.h"
#include "learner/test_rule.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::runner {

struct TrialReplay {
  // Cell indices (GridMap numbering) in visiting order: the start first, then each
  // step's cell. A step into a hazard lists the hazard cell and then the start it sends
  // the agent back to; a collision repeats the cell the agent stayed in.
  std::vector<std::uint32_t> cells;
  int steps = 0;
  int collisions = 0;
  // Each collision: the cell the agent stayed in and the direction it moved (grid::Action,
  // after slip) into a wall or the border, in order.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bumps;
  int hazards = 0;
  bool reached = false;  // entered the goal within step_cap steps
};

// Runs the test policy of `algorithm` on `tables` (learned in `world` with `params`; a
// satisficing learner acts by `rule`, as in the experiment's test trials) from
// world.start_state() for at most step_cap (>= 1) steps; every random draw comes from
// Rng(seed). Throws std::invalid_argument when the tables do not fit the world
// (num_states, 4 actions) or the algorithm's table kind.
TrialReplay replay_test_trial(learner::Algorithm algorithm, const learner::Tables& tables,
                              const learner::LearnerParams& params, const grid::GridWorld& world, int step_cap,
                              std::uint64_t seed, learner::SatisficingTestRule rule);

// The cell next to `cell` in direction `action` (grid::Action), or `cell` itself at the border.
std::uint32_t neighbour_cell(const grid::GridMap& map, std::uint32_t cell, std::uint32_t action);

}  // namespace satsim::runner
