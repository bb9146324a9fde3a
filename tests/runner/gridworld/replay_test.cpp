// The replay of a test trial drawn in the pictures (runner/gridworld/replay.h): the greedy
// path cell by cell, the step cap with its collisions, a hazard's cell before the return to
// the start, and tables of another shape refused.
#include "runner/gridworld/replay.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "tests/runner/gridworld/figure1_tables.h"

namespace satsim::runner {
namespace {

TEST(GridworldReplay, FollowsTheGreedyPathCellByCell) {
  const grid::GridWorld world(figure1_map(), 1.0);
  const learner::Tables q = shortest_path_q(world.map());
  const TrialReplay t = replay_test_trial(learner::Algorithm::Greedy, q, {}, world, 100, 1, learner::SatisficingTestRule::Uniform);
  const grid::GridMap& m = world.map();
  const std::vector<std::uint32_t> expected = {m.index(0, 0), m.index(1, 0), m.index(2, 0), m.index(3, 0),
                                               m.index(3, 1), m.index(4, 1), m.index(5, 1)};
  EXPECT_EQ(t.cells, expected);
  EXPECT_EQ(t.steps, 6);
  EXPECT_EQ(t.collisions, 0);
  EXPECT_TRUE(t.reached);
}

TEST(GridworldReplay, StopsAtTheCapAndCountsCollisions) {
  const grid::GridWorld world(figure1_map(), 1.0);
  learner::Tables q = shortest_path_q(world.map());
  q.q(world.start_state(), grid::West) = 2.0;  // into the border, forever
  const TrialReplay t = replay_test_trial(learner::Algorithm::Greedy, q, {}, world, 3, 1, learner::SatisficingTestRule::Uniform);
  EXPECT_EQ(t.cells, std::vector<std::uint32_t>(4, world.start_state()));
  EXPECT_EQ(t.steps, 3);
  EXPECT_EQ(t.collisions, 3);
  EXPECT_FALSE(t.reached);
}

TEST(GridworldReplay, ListsTheHazardCellBeforeTheReturnToStart) {
  // Bottom row S H G under an open row. East from S enters the hazard and goes back to S.
  const grid::GridWorld world(grid::parse_map("...\nSHG\n", "inline"), 1.0);
  learner::Tables q(6, 4, learner::TableKind::Q, 0.0);
  q.q(0, grid::East) = 1.0;
  const TrialReplay t = replay_test_trial(learner::Algorithm::Greedy, q, {}, world, 2, 1, learner::SatisficingTestRule::Uniform);
  EXPECT_EQ(t.cells, (std::vector<std::uint32_t>{0, 1, 0, 1, 0}));
  EXPECT_EQ(t.hazards, 2);
  EXPECT_FALSE(t.reached);
}

TEST(GridworldReplay, RejectsTablesOfAnotherShape) {
  const grid::GridWorld world(figure1_map(), 1.0);
  const learner::Tables small(3, 4, learner::TableKind::Q, 0.0);
  EXPECT_THROW(replay_test_trial(learner::Algorithm::Greedy, small, {}, world, 10, 1, learner::SatisficingTestRule::Uniform), std::invalid_argument);
  const learner::Tables gl(world.num_states(), 4, learner::TableKind::GainLoss, 0.0);
  EXPECT_THROW(replay_test_trial(learner::Algorithm::Greedy, gl, {}, world, 10, 1, learner::SatisficingTestRule::Uniform), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::runner
