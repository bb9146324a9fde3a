#pragma once
// The figure-1 world of scenarios/maps/figure1.txt and Q tables whose greedy path across it
// is known by hand, for the replay and picture tests.

#include <cstdint>
#include <filesystem>

#include "learner/tables.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::runner {

inline grid::GridMap figure1_map() {
  return grid::load_map(std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios/maps/figure1.txt");
}

// Q tables of the figure1 world whose greedy action follows the shortest path
// S(0,0) E E E N E E to G(5,1), and East everywhere else.
inline learner::Tables shortest_path_q(const grid::GridMap& map) {
  learner::Tables t(map.num_cells(), 4, learner::TableKind::Q, 0.0);
  for (std::uint32_t s = 0; s < map.num_cells(); ++s) t.q(s, grid::East) = 1.0;
  t.q(map.index(3, 0), grid::East) = 0.0;
  t.q(map.index(3, 0), grid::North) = 1.0;
  return t;
}

}  // namespace satsim::runner
