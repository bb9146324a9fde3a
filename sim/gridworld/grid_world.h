#pragma once
// The gridworld model of Section 4: a map, the slip probability and the rewards.
// Immutable once built; the agent's state is just a cell index held by the caller.
//
// Dynamics (Section 4.1): with probability rc the agent moves in the chosen direction,
// otherwise in one of the other three, uniformly. Moving into an obstacle or the border
// is a collision (penalty, the agent stays); entering the goal pays the goal reward and
// ends the epoch; entering a hazard pays the hazard penalty and sends the agent back to
// the start. Every step also pays `step`.

#include <array>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/reachability.h"

namespace satsim::grid {

enum Action : std::uint32_t { North = 0, South = 1, East = 2, West = 3 };  // the paper's {N, S, E, W}
inline constexpr std::uint32_t kNumActions = 4;

struct GridRewards {
  double goal = 1.0;        // entering the goal (the paper: +1)
  double collision = -1.0;  // bumping into an obstacle or the border (the paper: -1)
  double step = 0.0;        // added to every step (the paper: 0)
  double hazard = -1.0;     // entering a hazard cell
};

struct GridStep {
  std::uint32_t next;  // cell index after the step (the start after a hazard)
  double reward;       // including rewards.step
  bool terminal;       // entered the goal
  bool collided;       // bumped into an obstacle or the border and stayed
  bool hazard;         // entered a hazard and was sent to the start
};

class GridWorld {
 public:
  // rc in (0, 1]: probability of the intended move. Rewards must be finite. The map
  // must be consistent (cells sized width * height, `start` a Start and `goal` a Goal
  // cell); maps from parse_map and generate_random_world are. Throws
  // std::invalid_argument otherwise.
  GridWorld(GridMap map, double rc, GridRewards rewards = {});

  // One step from `state` (a cell index < num_states()) with `action` (< kNumActions).
  // One random draw, no allocation.
  GridStep step(std::uint32_t state, std::uint32_t action, Rng& rng) const {
    assert(state < num_states() && action < kNumActions);
    const Transition t = table_[state * kNumActions + actual_direction(action, rng)];
    return {t.next, reward_[t.outcome], t.outcome == kGoal, t.outcome == kCollision, t.outcome == kHazard};
  }

  // The slip draw alone: the direction actually taken for `action`. One uniform draw u
  // decides both whether the move slips (u >= rc) and, rescaled onto [0, 3), which of
  // the other three directions it takes.
  std::uint32_t actual_direction(std::uint32_t action, Rng& rng) const {
    const double u = rng.uniform01();
    if (u < rc_) return action;
    std::uint32_t other = static_cast<std::uint32_t>((u - rc_) * slip_scale_);
    if (other > 2) other = 2;  // rounding can land exactly on 3
    return other + (other >= action ? 1u : 0u);  // skip the intended direction
  }

  std::uint32_t num_states() const { return map_.num_cells(); }  // obstacle cells included, never entered
  std::uint32_t start_state() const { return map_.start; }
  std::uint32_t goal_state() const { return map_.goal; }
  const GridMap& map() const { return map_; }
  std::span<const std::uint32_t> open_cells() const { return open_; }  // learning-epoch starts
  double rc() const { return rc_; }
  const GridRewards& rewards() const { return rewards_; }

 private:
  enum Outcome : std::uint8_t { kMove, kCollision, kGoal, kHazard };
  struct Transition {
    std::uint32_t next;
    Outcome outcome;
  };

  GridMap map_;
  double rc_;
  double slip_scale_;  // 3 / (1 - rc): maps u in [rc, 1) onto [0, 3)
  GridRewards rewards_;
  std::array<double, 4> reward_;      // per Outcome, step reward included
  std::vector<Transition> table_;     // [state * kNumActions + direction], built once
  std::vector<std::uint32_t> open_;
};

}  // namespace satsim::grid
