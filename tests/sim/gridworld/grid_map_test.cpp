#include "sim/gridworld/grid_map.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "core/rng.h"
#include "sim/gridworld/random_world.h"

namespace satsim::grid {
namespace {

const std::string kMaps = std::string(SATSIM_SOURCE_DIR) + "/scenarios/maps/";

// The text of the error parse_map throws, or "" when it accepts the map.
std::string parse_error(const std::string& text) {
  try {
    (void)parse_map(text, "m.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GridMap, FirstLineIsTheNorthRowAndIndexIsRowMajorFromTheSouth) {
  const GridMap m = parse_map(
      "..G\n"
      "#H.\n"
      "S..\n",
      "m.txt");
  EXPECT_EQ(m.width, 3);
  EXPECT_EQ(m.height, 3);
  EXPECT_EQ(m.start, 0u);  // SW corner
  EXPECT_EQ(m.goal, 8u);   // NE corner: index 2 * 3 + 2
  EXPECT_EQ(m.at(0, 0), Cell::Start);
  EXPECT_EQ(m.at(0, 1), Cell::Obstacle);
  EXPECT_EQ(m.at(1, 1), Cell::Hazard);
  EXPECT_EQ(m.at(2, 2), Cell::Goal);
  EXPECT_EQ(m.index(1, 2), 7u);
  EXPECT_EQ(m.x_of(7), 1);
  EXPECT_EQ(m.y_of(7), 2);
  EXPECT_TRUE(m.contains(2, 2));
  EXPECT_FALSE(m.contains(3, 0));
  EXPECT_FALSE(m.contains(0, -1));
}

TEST(GridMap, OpenCellsLeaveOutObstaclesHazardsAndTheGoal) {
  const GridMap m = parse_map("..G\n#H.\nS..\n", "m.txt");
  // indices: row y=0: 0 S, 1, 2; y=1: 3 #, 4 H, 5; y=2: 6, 7, 8 G
  EXPECT_EQ(m.open_cells(), (std::vector<std::uint32_t>{0, 1, 2, 5, 6, 7}));
}

TEST(GridMap, CommentsBlankLinesAndTrailingWhitespaceAreIgnored) {
  const GridMap m = parse_map("; a comment\r\n\n.G  \t\r\n;another\nS.\r\n\n", "m.txt");
  EXPECT_EQ(format_map(m), ".G\nS.\n");
}

TEST(GridMap, FormatThenParseGivesTheSameMap) {
  for (const char* name : {"figure1.txt", "corridors16.txt", "hazard_cliff.txt"}) {
    const GridMap m = load_map(kMaps + name);
    EXPECT_EQ(parse_map(format_map(m), "again"), m) << name;
  }
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const GridMap m = generate_random_world({16, 16, 40, 10000}, rng);
    EXPECT_EQ(parse_map(format_map(m), "again"), m) << seed;
  }
}

TEST(GridMap, FormatWritesTheNorthRowFirst) {
  GridMap m;
  m.width = 2;
  m.height = 2;
  m.cells = {Cell::Start, Cell::Obstacle, Cell::Open, Cell::Goal};
  m.start = 0;
  m.goal = 3;
  EXPECT_EQ(format_map(m), ".G\nS#\n");
}

TEST(GridMap, ShippedMapsLoad) {
  const GridMap f = load_map(kMaps + "figure1.txt");
  EXPECT_EQ(f.width, 6);
  EXPECT_EQ(f.height, 4);
  EXPECT_EQ(f.start, f.index(0, 0));
  EXPECT_EQ(f.goal, f.index(5, 1));
  EXPECT_EQ(f.at(4, 0), Cell::Obstacle);  // the paper's (5,1), west of the lower-right cell
  EXPECT_EQ(f.at(3, 2), Cell::Obstacle);  // the paper's (4,3), above "three from the right, two from the bottom"

  const GridMap c = load_map(kMaps + "corridors16.txt");
  EXPECT_EQ(c.width, 16);
  EXPECT_EQ(c.height, 16);
  EXPECT_EQ(c.start, 0u);
  EXPECT_EQ(c.goal, 255u);

  const GridMap h = load_map(kMaps + "hazard_cliff.txt");
  EXPECT_EQ(h.width, 12);
  EXPECT_EQ(h.height, 4);
  EXPECT_EQ(h.goal, h.index(11, 0));
  for (int x = 1; x <= 10; ++x) EXPECT_EQ(h.at(x, 0), Cell::Hazard) << x;
}

TEST(GridMap, LoadNamesTheFileInErrors) {
  try {
    (void)load_map(kMaps + "no_such_map.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kMaps + "no_such_map.txt: cannot read file: No such file or directory");
  }
}

TEST(GridMapErrors, NoStart) {
  EXPECT_EQ(parse_error("; c\n..G\n...\n"), "m.txt:2: map has no start 'S'");
}

TEST(GridMapErrors, NoGoal) {
  EXPECT_EQ(parse_error("...\nS..\n"), "m.txt:1: map has no goal 'G'");
}

TEST(GridMapErrors, TwoGoals) {
  EXPECT_EQ(parse_error(".....G\n......\nSG....\n"),
            "m.txt:3:2: second goal 'G'; the first is at line 1, column 6 (a map has exactly one)");
}

TEST(GridMapErrors, TwoStarts) {
  EXPECT_EQ(parse_error("S.G\n..S\n"),
            "m.txt:2:3: second start 'S'; the first is at line 1, column 1 (a map has exactly one)");
}

TEST(GridMapErrors, RaggedRows) {
  EXPECT_EQ(parse_error("; c\n.....G\n.....\nS.....\n"),
            "m.txt:3:6: row is 5 cells wide, but the first row (line 2) is 6 (a map is rectangular)");
  EXPECT_EQ(parse_error("..G\n....\nS..\n"),
            "m.txt:2:4: row is 4 cells wide, but the first row (line 1) is 3 (a map is rectangular)");
}

TEST(GridMapErrors, UnknownCharacter) {
  EXPECT_EQ(parse_error("..G\n.x.\nS..\n"),
            "m.txt:2:2: unknown map character 'x'; expected '#', '.', 'S', 'G' or 'H'");
  // Whitespace inside a row is not trailing whitespace.
  EXPECT_EQ(parse_error("..G\n. .\nS..\n"),
            "m.txt:2:2: unknown map character byte 0x20; expected '#', '.', 'S', 'G' or 'H'");
  // A comment must start in column 1.
  EXPECT_EQ(parse_error("..G\nS.. ; note\n"),
            "m.txt:2:4: unknown map character byte 0x20; expected '#', '.', 'S', 'G' or 'H'");
}

TEST(GridMapErrors, EmptyFile) {
  EXPECT_EQ(parse_error(""), "m.txt:1: empty map file");
  EXPECT_EQ(parse_error("  \n\r\n"), "m.txt:1: empty map file");
}

TEST(GridMapErrors, ZeroByZero) {
  EXPECT_EQ(parse_error("; only a comment\n\n; and another\n"), "m.txt:1: no map rows, only comments (a 0x0 map)");
}

TEST(GridMapErrors, OneCell) {
  EXPECT_EQ(parse_error(";c\nS\n"), "m.txt:2: map is 1x1; it needs at least 2 cells (a start and a goal)");
}

TEST(GridMapErrors, UnreachableGoal) {
  EXPECT_EQ(parse_error("....#G\n....##\nS.....\n"), "m.txt:1:6: goal 'G' cannot be reached from the start 'S'");
  // A hazard is a wall for reachability: no path leads through it.
  EXPECT_EQ(parse_error("S.HG\n"), "m.txt:1:4: goal 'G' cannot be reached from the start 'S'");
}

TEST(GridMapErrors, EnclosedOpenCell) {
  EXPECT_EQ(parse_error("..#..G\n.#.#..\n..#...\nS.....\n"),
            "m.txt:2:3: open cell is walled in: it cannot be reached from the start 'S' (hazards count as walls)");
  EXPECT_EQ(parse_error("..H.G\n.H.H.\n..H..\nS....\n"),
            "m.txt:2:3: open cell is walled in: it cannot be reached from the start 'S' (hazards count as walls)");
}

TEST(GridMapErrors, CellsBehindTheGoalAreAccepted) {
  // The lower-right cell is reachable only through the goal; from it the goal is one move.
  EXPECT_EQ(parse_error("...G\nS.#.\n"), "");
}

TEST(GridMapErrors, SmallestMaps) {
  EXPECT_EQ(parse_error("SG\n"), "");
  EXPECT_EQ(parse_error("G\nS\n"), "");
}

}  // namespace
}  // namespace satsim::grid
