#pragma once
// A gridworld map (Section 4): a rectangle of cells with one start and one goal, and
// its plain-text form (scenarios/maps/README.md documents the format).
//
// Coordinates: x grows east, y grows north, both 0-based; y = 0 is the SOUTH row.
// The paper's 1-based cell (1,1) is index 0 (the SW corner) and (16,16) on a 16x16
// map is index 255 (the NE corner).

#include <cassert>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace satsim::grid {

enum class Cell : std::uint8_t { Open, Obstacle, Start, Goal, Hazard };

// Built once (by parse_map, generate_random_world or by hand) and then only read.
struct GridMap {
  int width = 16, height = 16;
  std::vector<Cell> cells;            // row-major, index = y * width + x
  std::uint32_t start = 0, goal = 0;  // cell indices of the one Start and the one Goal cell

  std::uint32_t num_cells() const { return static_cast<std::uint32_t>(width * height); }
  bool contains(int x, int y) const { return x >= 0 && x < width && y >= 0 && y < height; }
  // Precondition: contains(x, y).
  std::uint32_t index(int x, int y) const {
    assert(contains(x, y));
    return static_cast<std::uint32_t>(y * width + x);
  }
  int x_of(std::uint32_t i) const { return static_cast<int>(i % static_cast<std::uint32_t>(width)); }
  int y_of(std::uint32_t i) const { return static_cast<int>(i / static_cast<std::uint32_t>(width)); }
  Cell at(int x, int y) const { return cells[index(x, y)]; }
  Cell cell(std::uint32_t i) const { return cells[i]; }

  // Every non-obstacle cell except the goal and the hazards, in index order: the cells a
  // learning epoch may start from. Hazards are left out because the agent never stays
  // on one (entering it sends the agent back to the start).
  std::vector<std::uint32_t> open_cells() const;

  friend bool operator==(const GridMap&, const GridMap&) = default;
};

// The map character of a cell: '.', '#', 'S', 'G' or 'H'.
char cell_char(Cell c);

// Parses a plain-text map; the first map line is the NORTH row. '#' obstacle, '.' open,
// 'S' start, 'G' goal, 'H' hazard; lines starting with ';' are comments; blank lines are
// skipped; trailing whitespace (including '\r') is ignored. The map must be rectangular,
// have at least 2 cells, exactly one S and one G, and every non-hazard, non-obstacle
// cell must be reachable from S (hazards count as walls for this, see reachability.h).
// Throws InputError({source_name, line, column}, "", message) on the first problem; the
// line is always given (> 0), the column when one character is at fault.
GridMap parse_map(std::string_view text, const std::string& source_name);

// read_file(path) + parse_map(text, path.string()). A file that cannot be read gives
// read_file's InputError (line 0).
GridMap load_map(const std::filesystem::path& path);

// The text form of a map, one line per row from north to south, no comments:
// parse_map(format_map(m), any) == m for every valid map.
std::string format_map(const GridMap& map);

}  // namespace satsim::grid
