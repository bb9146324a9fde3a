#pragma once
// Which cells of a map the agent can get to, ignoring slip.
//
// The agent walks through Open, Start and Goal cells. Obstacles block it, and so do
// hazards for these purposes: entering one sends the agent back to the start, so no
// path leads through a hazard. The goal counts as walkable, so a pocket of cells behind
// the goal is accepted: from there the agent can still reach the goal.

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/gridworld/grid_map.h"

namespace satsim::grid {

inline bool is_walkable(Cell c) { return c != Cell::Obstacle && c != Cell::Hazard; }

// Breadth-first moves from cell `from` to every cell over walkable cells (N, S, E, W
// moves); -1 where unreachable (obstacles and hazards are always -1, `from` is 0).
std::vector<int> move_distances(const GridMap& map, std::uint32_t from);

// Shortest path length in moves from start to goal, ignoring slip; -1 if unreachable.
int shortest_path_length(const GridMap& map);

// The first reason a map breaks the "all open cells mutually reachable" rule.
struct ReachabilityProblem {
  enum class Kind { GoalUnreachable, CellUnreachable };
  Kind kind;
  std::uint32_t cell;  // the goal, or the first walkable cell (in index order) cut off from the start
};

// nullopt when the goal and every walkable cell can be reached from the start. The goal
// is checked first.
std::optional<ReachabilityProblem> find_reachability_problem(const GridMap& map);

}  // namespace satsim::grid
