#pragma once
// Random worlds of Section 4: N obstacles on distinct cells, never on the start (SW
// corner) or the goal (NE corner), placed so that every open cell can reach every
// other (a draw that breaks this is thrown away and redrawn).

#include <stdexcept>

#include "core/rng.h"
#include "sim/gridworld/grid_map.h"

namespace satsim::grid {

struct RandomWorldSpec {
  int width = 16, height = 16;  // cells; width * height >= 2
  int obstacles = 20;           // the paper uses 5 to 65 on 16x16
  int max_attempts = 10000;     // draws before giving up
};

// Deterministic given the Rng state: each attempt draws `obstacles` numbers (a partial
// Fisher-Yates shuffle of the cells other than start and goal), so the world of a seed
// never changes. Throws std::invalid_argument saying why when the spec is impossible:
// bad sizes, more obstacles than free cells, or no connected world in max_attempts.
GridMap generate_random_world(const RandomWorldSpec& spec, Rng& rng);

}  // namespace satsim::grid
