#include "sim/gridworld/corridor_world.h"

#include <algorithm>
#include <string>

#include "core/rng.h"

namespace satsim::grid {
namespace {

void require(bool ok, const std::string& why) {
  if (!ok) throw std::invalid_argument(why);
}

void check(const CorridorWorldSpec& s) {
  require(s.size_cells >= 4 && s.size_cells <= 1024, "size_cells must be in [4, 1024]");
  require(s.corridor_length_cells >= 1, "corridor_length_cells must be >= 1");
  require(s.corridor_width_cells >= 1, "corridor_width_cells must be >= 1");
  require(s.jag_cells >= 0, "jag_cells must be >= 0");
  // The wall, at its most displaced, keeps the first and last columns open: the start and
  // the goal stay outside it and every row has a way around on each side.
  const int west = (s.size_cells - s.corridor_length_cells) / 2;
  require(west - s.jag_cells >= 1 && west + s.jag_cells + s.corridor_length_cells <= s.size_cells - 1,
          "the wall (corridor_length_cells " + std::to_string(s.corridor_length_cells) + ", jag_cells " +
              std::to_string(s.jag_cells) + ") must leave the first and last columns open");
  require(!s.corridor_positions.empty(), "corridor_positions needs at least one corridor");
  std::vector<int> p = s.corridor_positions;
  std::sort(p.begin(), p.end());
  for (std::size_t i = 0; i < p.size(); ++i) {
    require(p[i] >= 1 && p[i] + s.corridor_width_cells - 1 <= s.size_cells,
            "corridor at " + std::to_string(p[i]) + " (width " + std::to_string(s.corridor_width_cells) +
                ") must lie within 1.." + std::to_string(s.size_cells));
    if (i > 0)
      require(p[i] > p[i - 1] + s.corridor_width_cells,
              "corridors at " + std::to_string(p[i - 1]) + " and " + std::to_string(p[i]) +
                  " overlap or touch; leave at least one row of wall between them");
  }
}

}  // namespace

GridMap generate_corridor_world(const CorridorWorldSpec& s) {
  check(s);
  const int n = s.size_cells, length = s.corridor_length_cells;
  const int west = (n - length) / 2;
  std::vector<int> offset(static_cast<std::size_t>(n));
  Rng rng(s.jag_seed);
  for (int row = 0; row < n; ++row) {
    int lo = -s.jag_cells, hi = s.jag_cells;
    if (row > 0) {
      lo = std::max(lo, offset[row - 1] - length);
      hi = std::min(hi, offset[row - 1] + length);
    }
    offset[row] = lo + static_cast<int>(rng.below(static_cast<std::uint32_t>(hi - lo + 1)));
  }
  std::vector<bool> corridor_row(static_cast<std::size_t>(n), false);
  for (int p : s.corridor_positions)
    for (int k = 0; k < s.corridor_width_cells; ++k) corridor_row[static_cast<std::size_t>(p - 1 + k)] = true;

  GridMap m;
  m.width = m.height = n;
  m.cells.assign(static_cast<std::size_t>(n * n), Cell::Open);
  for (int row = 0; row < n; ++row) {
    if (corridor_row[static_cast<std::size_t>(row)]) continue;
    for (int k = 0; k < length; ++k) {
      const int along = row, across = west + offset[row] + k;
      // Vertical: `along` is y and `across` is x; horizontal: the transpose.
      const int x = s.horizontal ? along : across, y = s.horizontal ? across : along;
      m.cells[m.index(x, y)] = Cell::Obstacle;
    }
  }
  m.start = m.index(0, 0);
  m.goal = m.index(n - 1, n - 1);
  m.cells[m.start] = Cell::Start;
  m.cells[m.goal] = Cell::Goal;
  return m;
}

}  // namespace satsim::grid
