#include "sim/gridworld/corridor_world.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/gridworld/reachability.h"

namespace satsim::grid {
namespace {

std::string why_not(const CorridorWorldSpec& spec) {
  try {
    (void)generate_corridor_world(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "built";
}

// Can the goal be reached from the start with every corridor row walled up (all but the
// border cells)? It must not: the wall has to seal, whatever its jag.
bool goal_reachable_without_corridors(GridMap m, const CorridorWorldSpec& s) {
  for (int p : s.corridor_positions)
    for (int k = 0; k < s.corridor_width_cells; ++k)
      for (int across = 1; across < m.width - 1; ++across) {
        const int along = p - 1 + k;
        const int x = s.horizontal ? along : across, y = s.horizontal ? across : along;
        m.cells[m.index(x, y)] = Cell::Obstacle;
      }
  return shortest_path_length(m) >= 0;
}

TEST(CorridorWorld, AStraightWallIsCentredWithItsCorridorsWhereAsked) {
  CorridorWorldSpec s;
  s.size_cells = 6;
  s.corridor_length_cells = 2;
  s.corridor_positions = {2, 5};
  s.jag_cells = 0;
  // (6 - 2) / 2 = 2: the wall fills 0-based columns 2 and 3; rows 2 and 5 (1-based) are open.
  EXPECT_EQ(format_map(generate_corridor_world(s)),
            "..##.G\n"
            "......\n"
            "..##..\n"
            "..##..\n"
            "......\n"
            "S.##..\n");
  s.horizontal = true;  // the transpose: the wall fills rows 3 and 4 (1-based), open in columns 2 and 5
  EXPECT_EQ(format_map(generate_corridor_world(s)),
            ".....G\n"
            "......\n"
            "#.##.#\n"
            "#.##.#\n"
            "......\n"
            "S.....\n");
}

TEST(CorridorWorld, TheDefaultMemberIsTheCriteriasWorld) {
  const CorridorWorldSpec s;  // docs/results/corridor-family.md, criteria 1-6
  const GridMap m = generate_corridor_world(s);
  ASSERT_EQ(m.width, 16);
  EXPECT_EQ(m.start, 0u);
  EXPECT_EQ(m.goal, 255u);
  int moved = 0, previous = -1;
  for (int y = 0; y < 16; ++y) {
    int first = -1, count = 0;
    for (int x = 0; x < 16; ++x)
      if (m.at(x, y) == Cell::Obstacle) {
        if (first < 0) first = x;
        ++count;
      }
    if (y == 3 || y == 12) {  // the corridors, rows 4 and 13 (1-based)
      EXPECT_EQ(count, 0) << "row " << y;
      continue;
    }
    EXPECT_EQ(count, 2) << "row " << y;
    EXPECT_GE(first, 6) << "row " << y;  // centred at column 7 (0-based), moved by at most 1
    EXPECT_LE(first, 8) << "row " << y;
    for (int x = first; x < first + count; ++x) EXPECT_EQ(m.at(x, y), Cell::Obstacle);
    if (previous >= 0 && first != previous) ++moved;
    previous = first;
  }
  EXPECT_GT(moved, 0);  // irregular
  EXPECT_FALSE(goal_reachable_without_corridors(m, s));
  EXPECT_EQ(parse_map(format_map(m), "generated"), m);  // a valid map: every open cell reachable
}

TEST(CorridorWorld, EveryJaggedWallSealsAndTheSeedDecidesTheJag) {
  for (int length : {1, 2, 3})
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      CorridorWorldSpec s;
      s.corridor_length_cells = length;
      s.jag_cells = 2;
      s.jag_seed = seed;
      SCOPED_TRACE("length " + std::to_string(length) + " seed " + std::to_string(seed));
      const GridMap m = generate_corridor_world(s);
      EXPECT_FALSE(goal_reachable_without_corridors(m, s));
      EXPECT_EQ(parse_map(format_map(m), "generated"), m);
      EXPECT_EQ(generate_corridor_world(s), m);
    }
  CorridorWorldSpec a, b;
  b.jag_seed = 2;
  EXPECT_NE(generate_corridor_world(a), generate_corridor_world(b));
}

TEST(CorridorWorld, ImpossibleSpecsSayWhy) {
  CorridorWorldSpec s;
  s.corridor_positions = {4, 5};
  EXPECT_EQ(why_not(s), "corridors at 4 and 5 overlap or touch; leave at least one row of wall between them");
  s.corridor_positions = {4, 16};
  s.corridor_width_cells = 2;
  EXPECT_EQ(why_not(s), "corridor at 16 (width 2) must lie within 1..16");
  s = {};
  s.corridor_length_cells = 14;
  EXPECT_EQ(why_not(s),
            "the wall (corridor_length_cells 14, jag_cells 1) must leave the first and last columns open");
  s = {};
  s.corridor_positions.clear();
  EXPECT_EQ(why_not(s), "corridor_positions needs at least one corridor");
}

}  // namespace
}  // namespace satsim::grid
