#include "sim/gridworld/reachability.h"

#include <gtest/gtest.h>

#include <string>

namespace satsim::grid {
namespace {

const std::string kMaps = std::string(SATSIM_SOURCE_DIR) + "/scenarios/maps/";

// A map built by hand, bypassing parse_map's checks. Rows are given north first.
GridMap by_hand(const std::vector<std::string>& rows) {
  GridMap m;
  m.width = static_cast<int>(rows.front().size());
  m.height = static_cast<int>(rows.size());
  m.cells.resize(m.num_cells());
  for (int r = 0; r < m.height; ++r) {
    for (int x = 0; x < m.width; ++x) {
      const int y = m.height - 1 - r;
      const char c = rows[r][x];
      const Cell cell = c == '#' ? Cell::Obstacle : c == 'S' ? Cell::Start : c == 'G' ? Cell::Goal
                      : c == 'H' ? Cell::Hazard : Cell::Open;
      m.cells[m.index(x, y)] = cell;
      if (cell == Cell::Start) m.start = m.index(x, y);
      if (cell == Cell::Goal) m.goal = m.index(x, y);
    }
  }
  return m;
}

TEST(Reachability, ShortestPathOnAHandDrawnMaze) {
  // S up the west side, over the top, down column 3, along the bottom, up column 5, to G:
  // (0,0) (0,1) (0,2) (1,2) (2,2) (2,1) (2,0) (3,0) (4,0) (4,1) (4,2) (5,2) = 11 moves.
  const GridMap m = by_hand({
      "...#.G",
      ".#.#.#",
      "S#....",
  });
  EXPECT_EQ(shortest_path_length(m), 11);
  const std::vector<int> d = move_distances(m, m.start);
  EXPECT_EQ(d[m.index(2, 0)], 6);
  EXPECT_EQ(d[m.index(5, 0)], 9);
  EXPECT_EQ(d[m.index(1, 0)], -1);  // obstacle
  EXPECT_EQ(d[m.start], 0);
}

TEST(Reachability, UnreachableGoalIsMinusOne) {
  const GridMap m = by_hand({
      "..#G",
      "..##",
      "S...",
  });
  EXPECT_EQ(shortest_path_length(m), -1);
  const auto p = find_reachability_problem(m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, ReachabilityProblem::Kind::GoalUnreachable);
  EXPECT_EQ(p->cell, m.goal);
}

TEST(Reachability, NoPathLeadsThroughAHazard) {
  EXPECT_EQ(shortest_path_length(by_hand({"SHG"})), -1);
  EXPECT_EQ(shortest_path_length(by_hand({"...", "SHG"})), 4);
}

TEST(Reachability, TheGoalIsCheckedFirstThenCellsInIndexOrder) {
  // S and (0,1) are boxed in together: everything else is cut off, the goal is reported.
  const GridMap m = by_hand({
      "....G",
      "#....",
      ".#...",
      "S#...",
  });
  const auto p = find_reachability_problem(m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, ReachabilityProblem::Kind::GoalUnreachable);

  // The pocket (0,2)-(0,3) on the west edge is cut off; (0,2) comes first in index order.
  const GridMap n = by_hand({
      ".#..G",
      ".#...",
      "#....",
      "S....",
  });
  const auto q = find_reachability_problem(n);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->kind, ReachabilityProblem::Kind::CellUnreachable);
  EXPECT_EQ(q->cell, n.index(0, 2));
  EXPECT_EQ(shortest_path_length(n), 7);
}

TEST(Reachability, ShippedMaps) {
  EXPECT_EQ(shortest_path_length(load_map(kMaps + "figure1.txt")), 6);
  // 11 along the cliff if hazards could be walked through; 13 around them.
  EXPECT_EQ(shortest_path_length(load_map(kMaps + "hazard_cliff.txt")), 13);
  EXPECT_EQ(shortest_path_length(load_map(kMaps + "corridors16.txt")), 30);
}

TEST(Reachability, TheCentralWallLeavesOnlyTheTwoCorridors) {
  GridMap m = load_map(kMaps + "corridors16.txt");
  const std::uint32_t north = m.index(8, 12), south = m.index(8, 3);  // the paper's (9,13) and (9,4)
  ASSERT_EQ(m.cells[north], Cell::Open);
  ASSERT_EQ(m.cells[south], Cell::Open);
  m.cells[north] = Cell::Obstacle;
  EXPECT_EQ(shortest_path_length(m), 30);  // the south corridor is as short
  m.cells[south] = Cell::Obstacle;
  EXPECT_EQ(shortest_path_length(m), -1);
  m.cells[north] = Cell::Open;
  EXPECT_EQ(shortest_path_length(m), 30);
}

}  // namespace
}  // namespace satsim::grid
