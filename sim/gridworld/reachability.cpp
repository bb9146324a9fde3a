#include "sim/gridworld/reachability.h"

namespace satsim::grid {

std::vector<int> move_distances(const GridMap& map, std::uint32_t from) {
  std::vector<int> dist(map.num_cells(), -1);
  if (!is_walkable(map.cell(from))) return dist;
  std::vector<std::uint32_t> queue{from};
  dist[from] = 0;
  constexpr int dx[4] = {0, 0, 1, -1}, dy[4] = {1, -1, 0, 0};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t c = queue[head];
    const int x = map.x_of(c), y = map.y_of(c);
    for (int d = 0; d < 4; ++d) {
      const int nx = x + dx[d], ny = y + dy[d];
      if (!map.contains(nx, ny)) continue;
      const std::uint32_t n = map.index(nx, ny);
      if (dist[n] >= 0 || !is_walkable(map.cell(n))) continue;
      dist[n] = dist[c] + 1;
      queue.push_back(n);
    }
  }
  return dist;
}

int shortest_path_length(const GridMap& map) { return move_distances(map, map.start)[map.goal]; }

std::optional<ReachabilityProblem> find_reachability_problem(const GridMap& map) {
  const std::vector<int> dist = move_distances(map, map.start);
  if (dist[map.goal] < 0) return ReachabilityProblem{ReachabilityProblem::Kind::GoalUnreachable, map.goal};
  for (std::uint32_t i = 0; i < map.num_cells(); ++i)
    if (is_walkable(map.cell(i)) && dist[i] < 0)
      return ReachabilityProblem{ReachabilityProblem::Kind::CellUnreachable, i};
  return std::nullopt;
}

}  // namespace satsim::grid
