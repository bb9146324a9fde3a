#include "sim/gridworld/grid_map.h"

namespace satsim::grid {

std::vector<std::uint32_t> GridMap::open_cells() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < num_cells(); ++i)
    if (cells[i] != Cell::Obstacle && cells[i] != Cell::Hazard && i != goal) out.push_back(i);
  return out;
}

char cell_char(Cell c) {
  switch (c) {
    case Cell::Open: return '.';
    case Cell::Obstacle: return '#';
    case Cell::Start: return 'S';
    case Cell::Goal: return 'G';
    case Cell::Hazard: return 'H';
  }
  return '?';
}

}  // namespace satsim::grid
