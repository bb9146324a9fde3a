#include "sim/gridworld/grid_world.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/number_text.h"

namespace satsim::grid {
namespace {

void check_map(const GridMap& m) {
  if (m.width < 1 || m.height < 1 || m.width * m.height < 2)
    throw std::invalid_argument("GridWorld: the map must have at least 2 cells");
  if (m.cells.size() != m.num_cells())
    throw std::invalid_argument("GridWorld: the map has " + std::to_string(m.cells.size()) + " cells, expected " +
                                std::to_string(m.width) + "x" + std::to_string(m.height));
  if (m.start >= m.num_cells() || m.cells[m.start] != Cell::Start)
    throw std::invalid_argument("GridWorld: map.start must index a Start cell");
  if (m.goal >= m.num_cells() || m.cells[m.goal] != Cell::Goal)
    throw std::invalid_argument("GridWorld: map.goal must index a Goal cell");
}

}  // namespace

GridWorld::GridWorld(GridMap map, double rc, GridRewards rewards)
    : map_(std::move(map)), rc_(rc), slip_scale_(0.0), rewards_(rewards), reward_{}, table_{}, open_{} {
  check_map(map_);
  if (!(rc > 0.0 && rc <= 1.0))  // written so that NaN fails too
    throw std::invalid_argument("GridWorld: rc must be in (0, 1], got " + shortest_number(rc));
  if (!std::isfinite(rewards.goal) || !std::isfinite(rewards.collision) || !std::isfinite(rewards.step) ||
      !std::isfinite(rewards.hazard))
    throw std::invalid_argument("GridWorld: rewards must be finite");
  slip_scale_ = rc < 1.0 ? 3.0 / (1.0 - rc) : 0.0;

  reward_[kMove] = rewards.step;
  reward_[kCollision] = rewards.collision + rewards.step;
  reward_[kGoal] = rewards.goal + rewards.step;
  reward_[kHazard] = rewards.hazard + rewards.step;

  // Every (cell, direction) outcome is fixed by the map, so it is worked out here once
  // and the step is a table lookup. Indexed by Action: North, South, East, West.
  constexpr int dx[kNumActions] = {0, 0, 1, -1}, dy[kNumActions] = {1, -1, 0, 0};
  table_.resize(static_cast<std::size_t>(num_states()) * kNumActions);
  for (std::uint32_t s = 0; s < num_states(); ++s) {
    for (std::uint32_t d = 0; d < kNumActions; ++d) {
      const int x = map_.x_of(s) + dx[d], y = map_.y_of(s) + dy[d];
      Transition& t = table_[s * kNumActions + d];
      if (!map_.contains(x, y) || map_.at(x, y) == Cell::Obstacle) {
        t = {s, kCollision};
      } else if (map_.at(x, y) == Cell::Goal) {
        t = {map_.index(x, y), kGoal};
      } else if (map_.at(x, y) == Cell::Hazard) {
        t = {map_.start, kHazard};
      } else {
        t = {map_.index(x, y), kMove};
      }
    }
  }
  open_ = map_.open_cells();
}

}  // namespace satsim::grid
