#include "sim/gridworld/random_world.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/atomic_file.h"

namespace satsim::grid {
namespace {

// An independent flood fill over non-obstacle cells (random worlds have no hazards).
int count_reachable_from_start(const GridMap& m) {
  std::vector<char> seen(m.num_cells(), 0);
  std::vector<std::uint32_t> stack{m.start};
  seen[m.start] = 1;
  int count = 0;
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    ++count;
    const int x = m.x_of(c), y = m.y_of(c);
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int d = 0; d < 4; ++d) {
      if (!m.contains(nx[d], ny[d])) continue;
      const std::uint32_t n = m.index(nx[d], ny[d]);
      if (seen[n] || m.cells[n] == Cell::Obstacle) continue;
      seen[n] = 1;
      stack.push_back(n);
    }
  }
  return count;
}

std::string invalid_argument_text(const RandomWorldSpec& spec) {
  Rng rng(1);
  try {
    (void)generate_random_world(spec, rng);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RandomWorld, FollowsThePapersRulesOverManySeeds) {
  for (int obstacles : {0, 5, 20, 35, 50, 65}) {
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      Rng rng(derive_named_seed(seed, "world"));
      const GridMap m = generate_random_world({16, 16, obstacles, 10000}, rng);
      ASSERT_EQ(m.width, 16);
      ASSERT_EQ(m.height, 16);
      ASSERT_EQ(m.cells.size(), 256u);
      ASSERT_EQ(m.start, 0u);    // the paper's (1,1)
      ASSERT_EQ(m.goal, 255u);   // the paper's (16,16)
      ASSERT_EQ(m.cells[0], Cell::Start);
      ASSERT_EQ(m.cells[255], Cell::Goal);
      int obstacle_cells = 0, other = 0;
      for (Cell c : m.cells) {
        obstacle_cells += c == Cell::Obstacle;
        other += c != Cell::Obstacle && c != Cell::Open && c != Cell::Start && c != Cell::Goal;
      }
      // Distinct cells: exactly `obstacles` cells hold one.
      ASSERT_EQ(obstacle_cells, obstacles) << "seed " << seed;
      ASSERT_EQ(other, 0);
      // Every non-obstacle cell, goal included, is reachable from the start.
      ASSERT_EQ(count_reachable_from_start(m), 256 - obstacles) << "seed " << seed << "\n" << format_map(m);
    }
  }
}

TEST(RandomWorld, IsDeterministicForASeed) {
  Rng a(7), b(7);
  const GridMap first = generate_random_world({}, a);
  EXPECT_EQ(generate_random_world({}, b), first);
  EXPECT_EQ(a, b);  // and leaves the two streams in the same state
  EXPECT_NE(generate_random_world({}, a), first);  // the next world of the stream differs
}

TEST(RandomWorld, DifferentSeedsGiveDifferentWorlds) {
  std::set<std::string> worlds;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(seed);
    worlds.insert(format_map(generate_random_world({16, 16, 20, 10000}, rng)));
  }
  EXPECT_EQ(worlds.size(), 100u);
}

TEST(RandomWorld, TheWorldOfASeedNeverChanges) {
  // Results of recorded runs depend on this world; change the generator only on purpose.
  Rng rng(42);
  const std::string text = format_map(generate_random_world({16, 16, 20, 10000}, rng));
  EXPECT_EQ(hex64(fnv1a64(text)), "5e57c6080834617f") << text;
}

TEST(RandomWorld, RedrawsUntilConnected) {
  // 3x3 with 4 obstacles: only 6 of the C(7,4) = 35 draws leave a connected world, the
  // monotone staircases from S to G; every world returned is one of them.
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const GridMap m = generate_random_world({3, 3, 4, 10000}, rng);
    EXPECT_EQ(count_reachable_from_start(m), 5) << format_map(m);
    seen.insert(format_map(m));
  }
  EXPECT_EQ(seen.size(), 6u);
  // With 5 obstacles the 4 cells left cannot join S to G: every draw is rejected.
  EXPECT_EQ(invalid_argument_text({3, 3, 5, 100}),
            "random world 3x3: no placement of 5 obstacles kept every open cell reachable in 100 attempts");
}

TEST(RandomWorld, SmallestWorld) {
  Rng rng(1);
  EXPECT_EQ(format_map(generate_random_world({2, 1, 0, 1}, rng)), "SG\n");
  Rng rng2(1);
  EXPECT_EQ(format_map(generate_random_world({1, 2, 0, 1}, rng2)), "G\nS\n");
}

TEST(RandomWorld, ImpossibleSpecsSayWhy) {
  EXPECT_EQ(invalid_argument_text({16, 16, 255, 10000}),
            "random world 16x16: 255 obstacles do not fit: at most 254 cells are free besides the start and goal");
  EXPECT_EQ(invalid_argument_text({16, 16, 200, 20}),
            "random world 16x16: no placement of 200 obstacles kept every open cell reachable in 20 attempts");
  EXPECT_EQ(invalid_argument_text({1, 1, 0, 10}), "random world 1x1: needs at least 2 cells (a start and a goal)");
  EXPECT_EQ(invalid_argument_text({0, 16, 0, 10}), "random world 0x16: width and height must be in [1, 4096]");
  EXPECT_EQ(invalid_argument_text({16, 16, -1, 10}), "random world 16x16: obstacles must be >= 0, got -1");
  EXPECT_EQ(invalid_argument_text({16, 16, 5, 0}), "random world 16x16: max_attempts must be >= 1, got 0");
}

}  // namespace
}  // namespace satsim::grid
