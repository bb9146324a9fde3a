#pragma once
// The corridor-world family of Section 4.2: a square world with the test start in the SW
// corner, the goal in the NE corner and one irregular wall across the centre that leaves
// only narrow corridors through it (docs/results/corridor-family.md says which member is
// the default and why). The wall runs south to north (vertical) or west to east
// (horizontal, the vertical world transposed, so the two differ by symmetry alone).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sim/gridworld/grid_map.h"

namespace satsim::grid {

struct CorridorWorldSpec {
  int size_cells = 16;                      // the world is size x size
  bool horizontal = false;                  // false: the wall runs south-north and splits west from east
  int corridor_length_cells = 2;            // the wall's thickness, so every corridor's length
  int corridor_width_cells = 1;             // cells across each corridor
  std::vector<int> corridor_positions{4, 13};  // 1-based first cell of each corridor along the wall
                                               // (rows from the south; columns from the west if horizontal)
  int jag_cells = 1;                        // the wall moves at most this far from the centre in any row
  std::uint64_t jag_seed = 1;               // draws the row-to-row moves
};

// Deterministic in the spec. The wall's reference position is centred (its west face in
// 0-based column (size - length) / 2); each row's offset from it is drawn uniformly from
// [-jag, jag], restricted to within `length` of the previous row's so that consecutive rows
// of the wall overlap or touch corner to side, which no N/S/E/W move can pass. Throws
// std::invalid_argument saying why when the spec cannot be built: sizes out of range, a
// corridor off the wall, corridors that overlap or touch (they would be one wider corridor),
// or a wall that could reach the border columns.
GridMap generate_corridor_world(const CorridorWorldSpec& spec);

}  // namespace satsim::grid
