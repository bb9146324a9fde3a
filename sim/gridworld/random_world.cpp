#include "sim/gridworld/random_world.h"

#include <string>
#include <utility>

#include "sim/gridworld/reachability.h"

namespace satsim::grid {
namespace {

constexpr int kMaxSide = 4096;  // keeps width * height far from int overflow

std::string size_text(const RandomWorldSpec& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

void check_spec(const RandomWorldSpec& s) {
  const std::string what = "random world " + size_text(s) + ": ";
  if (s.width < 1 || s.height < 1 || s.width > kMaxSide || s.height > kMaxSide)
    throw std::invalid_argument(what + "width and height must be in [1, " + std::to_string(kMaxSide) + "]");
  if (s.width * s.height < 2)
    throw std::invalid_argument(what + "needs at least 2 cells (a start and a goal)");
  if (s.obstacles < 0)
    throw std::invalid_argument(what + "obstacles must be >= 0, got " + std::to_string(s.obstacles));
  const int free_cells = s.width * s.height - 2;
  if (s.obstacles > free_cells)
    throw std::invalid_argument(what + std::to_string(s.obstacles) + " obstacles do not fit: at most " +
                                std::to_string(free_cells) + " cells are free besides the start and goal");
  if (s.max_attempts < 1)
    throw std::invalid_argument(what + "max_attempts must be >= 1, got " + std::to_string(s.max_attempts));
}

}  // namespace

GridMap generate_random_world(const RandomWorldSpec& spec, Rng& rng) {
  check_spec(spec);
  GridMap map;
  map.width = spec.width;
  map.height = spec.height;
  map.start = map.index(0, 0);
  map.goal = map.index(spec.width - 1, spec.height - 1);

  // The cells an obstacle may take, in index order; each attempt shuffles a prefix of it.
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t i = 0; i < map.num_cells(); ++i)
    if (i != map.start && i != map.goal) candidates.push_back(i);
  const auto n = static_cast<std::uint32_t>(candidates.size());
  const auto k = static_cast<std::uint32_t>(spec.obstacles);

  for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
    map.cells.assign(map.num_cells(), Cell::Open);
    map.cells[map.start] = Cell::Start;
    map.cells[map.goal] = Cell::Goal;
    for (std::uint32_t i = 0; i < k; ++i) {
      std::swap(candidates[i], candidates[i + rng.below(n - i)]);
      map.cells[candidates[i]] = Cell::Obstacle;
    }
    if (!find_reachability_problem(map)) return map;
  }
  throw std::invalid_argument("random world " + size_text(spec) + ": no placement of " +
                              std::to_string(spec.obstacles) + " obstacles kept every open cell reachable in " +
                              std::to_string(spec.max_attempts) + " attempts");
}

}  // namespace satsim::grid
