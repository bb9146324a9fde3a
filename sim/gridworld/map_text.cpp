// parse_map, load_map and format_map: the plain-text map format of grid_map.h.
#include <cstdio>
#include <optional>
#include <string>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/reachability.h"

namespace satsim::grid {
namespace {

std::optional<Cell> cell_from_char(char c) {
  switch (c) {
    case '.': return Cell::Open;
    case '#': return Cell::Obstacle;
    case 'S': return Cell::Start;
    case 'G': return Cell::Goal;
    case 'H': return Cell::Hazard;
    default: return std::nullopt;
  }
}

std::string quoted(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7F) return std::string("'") + c + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02X", static_cast<unsigned>(u));
  return buf;
}

bool is_trailing_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// One map row as read: its characters (trailing whitespace cut) and its file line.
struct Row {
  std::string_view text;
  int line;
};

struct Found {
  int line = 0, column = 0;
};

}  // namespace

GridMap parse_map(std::string_view text, const std::string& source_name) {
  const auto fail = [&](int line, int column, const std::string& message) {
    throw InputError({source_name, line, column}, "", message);
  };

  std::vector<Row> rows;
  Found start, goal;
  int line = 0;
  bool any_content = false;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view s = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line;
    while (!s.empty() && is_trailing_space(s.back())) s.remove_suffix(1);
    if (!s.empty()) any_content = true;
    if (s.empty() || s.front() == ';') continue;

    for (std::size_t i = 0; i < s.size(); ++i) {
      const int column = static_cast<int>(i) + 1;
      const std::optional<Cell> c = cell_from_char(s[i]);
      if (!c) fail(line, column, "unknown map character " + quoted(s[i]) + "; expected '#', '.', 'S', 'G' or 'H'");
      Found* first = *c == Cell::Start ? &start : *c == Cell::Goal ? &goal : nullptr;
      if (first == nullptr) continue;
      if (first->line > 0)
        fail(line, column, std::string("second ") + (*c == Cell::Start ? "start 'S'" : "goal 'G'") +
                               "; the first is at line " + std::to_string(first->line) + ", column " +
                               std::to_string(first->column) + " (a map has exactly one)");
      *first = {line, column};
    }
    if (!rows.empty() && s.size() != rows.front().text.size()) {
      const std::size_t width = rows.front().text.size();
      fail(line, static_cast<int>(std::min(s.size(), width)) + 1,
           "row is " + std::to_string(s.size()) + " cells wide, but the first row (line " +
               std::to_string(rows.front().line) + ") is " + std::to_string(width) + " (a map is rectangular)");
    }
    rows.push_back({s, line});
  }

  if (!any_content) fail(1, 0, "empty map file");
  if (rows.empty()) fail(1, 0, "no map rows, only comments (a 0x0 map)");
  const int width = static_cast<int>(rows.front().text.size());
  const int height = static_cast<int>(rows.size());
  if (width * height < 2)
    fail(rows.front().line, 0, "map is 1x1; it needs at least 2 cells (a start and a goal)");
  if (start.line == 0) fail(rows.front().line, 0, "map has no start 'S'");
  if (goal.line == 0) fail(rows.front().line, 0, "map has no goal 'G'");

  GridMap map;
  map.width = width;
  map.height = height;
  map.cells.resize(map.num_cells());
  for (int r = 0; r < height; ++r) {
    const int y = height - 1 - r;  // the first row is the north row
    for (int x = 0; x < width; ++x) {
      const Cell c = *cell_from_char(rows[r].text[x]);
      map.cells[map.index(x, y)] = c;
      if (c == Cell::Start) map.start = map.index(x, y);
      if (c == Cell::Goal) map.goal = map.index(x, y);
    }
  }

  if (const auto problem = find_reachability_problem(map)) {
    const int r = height - 1 - map.y_of(problem->cell);
    const int column = map.x_of(problem->cell) + 1;
    if (problem->kind == ReachabilityProblem::Kind::GoalUnreachable)
      fail(rows[r].line, column, "goal 'G' cannot be reached from the start 'S'");
    fail(rows[r].line, column,
         "open cell is walled in: it cannot be reached from the start 'S' (hazards count as walls)");
  }
  return map;
}

GridMap load_map(const std::filesystem::path& path) { return parse_map(read_file(path), path.string()); }

std::string format_map(const GridMap& map) {
  std::string out;
  out.reserve(static_cast<std::size_t>((map.width + 1) * map.height));
  for (int y = map.height - 1; y >= 0; --y) {
    for (int x = 0; x < map.width; ++x) out += cell_char(map.at(x, y));
    out += '\n';
  }
  return out;
}

}  // namespace satsim::grid
