#include "runner/following/training.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "config/scenario.h"
#include "runner/following/experiment.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

// Two simulated minutes of training on population member 0 of seed 5.
const char* kTraining = R"(mode = "car_following"
name = "training"
seed = 5
[simulation]
train_duration_s = 120
[learner]
tremble_H = 0    # without the tremble an entry moves only when its action is updated
[phases]
run = "train"
)";

config::FollowingScenario load(const std::vector<config::Override>& ov = {}) {
  return std::get<config::FollowingScenario>(
      config::load_scenario_text(kTraining, "training.toml", kScenarios, ov).spec);
}

TrainingResult train(const config::FollowingScenario& s) { return train_pedal(s, following_population(s)[0]); }

// Actions of state s that were ever updated: with no tremble an update is the only thing
// that moves G or L off its initial 1 (0.9 x 1 + 0.1 (r + gamma x future) = 1 only by
// coincidence).
int updated_actions(const learner::Tables& t, std::uint32_t s) {
  int n = 0;
  for (learner::ActionId a = 0; a < t.num_actions(); ++a) n += t.g(s, a) != 1.0 || t.l(s, a) != 1.0 ? 1 : 0;
  return n;
}

TEST(FollowingTraining, PaperExplorationLeavesActionsUntriedInVisitedStates) {
  // The reward-rich lock-in: states visited three times or more, yet with an action never tried.
  const TrainingResult r = train(load());
  int locked = 0, often = 0;
  for (std::uint32_t s = 0; s < r.visits.size(); ++s) {
    if (r.visits[s] < 3) continue;
    ++often;
    locked += updated_actions(r.tables, s) < 3 ? 1 : 0;
  }
  EXPECT_GT(often, 3);
  EXPECT_GT(locked, 0);
}

TEST(FollowingTraining, MinTriesPerActionTriesEveryActionOfAStateKTimes) {
  // k = 1: a state visited 3 times or more has had each of its 3 actions updated; a state
  // visited v < 3 times has at most v updated actions.
  const TrainingResult once = train(load({{"learner.min_tries_per_action", "1"}}));
  int often = 0;
  for (std::uint32_t s = 0; s < once.visits.size(); ++s) {
    SCOPED_TRACE(s);
    if (once.visits[s] >= 3) {
      ++often;
      EXPECT_EQ(updated_actions(once.tables, s), 3);
    } else {
      EXPECT_LE(updated_actions(once.tables, s), static_cast<int>(once.visits[s]));
    }
  }
  EXPECT_GT(often, 3);
  // k = 2: one action can take a state's first two visits; from the third on another must
  // be tried, so only states visited once or twice can have tried just one action.
  const TrainingResult twice = train(load({{"learner.min_tries_per_action", "2"}}));
  std::uint64_t rare = 0;
  for (std::uint64_t v : twice.visits) rare += v == 1 || v == 2 ? 1u : 0u;
  EXPECT_LE(twice.states_one_action_tried, rare);
  EXPECT_GT(twice.states_visited, 3u);
}

TEST(FollowingTraining, LearnerSeedChangesExplorationButNotTheDriver) {
  const config::FollowingScenario one = load({{"learner.seed", "1"}}), two = load({{"learner.seed", "2"}});
  const TrainingResult a = train(one), b = train(two), a2 = train(one);
  EXPECT_EQ(a.learner_seed, a2.learner_seed);
  EXPECT_EQ(a.log_csv, a2.log_csv);
  EXPECT_NE(a.learner_seed, b.learner_seed);
  EXPECT_NE(a.log_csv, b.log_csv);                        // other exploration, other forces ...
  EXPECT_EQ(following_population(one)[0].seed, following_population(two)[0].seed);  // ... same trainer
  EXPECT_EQ(following_learner_seed(load()), derive_named_seed(5, "learner"));  // 0: from the root seed
}

TEST(FollowingTraining, DangerPenaltyPenalisesTimeUnderTheDangerHeadway) {
  // A trainer who wants 0.5 s of headway, under the 0.7 s danger line, never collides in
  // two minutes behind this lead but spends time in danger.
  const std::vector<config::Override> close{{"phases.train.time_headway_s", "0.5"}};
  const TrainingResult paper = train(load(close));
  EXPECT_EQ(paper.metrics.collisions, 0u);
  EXPECT_GT(paper.metrics.danger_fraction, 0.01);  // 3.5 % of the two minutes
  EXPECT_EQ(paper.penalised_decisions, 0u);  // collisions are the only penalty
  auto with_penalty = close;
  with_penalty.push_back({"reward.danger_penalty", "1"});
  const TrainingResult penalised = train(load(with_penalty));
  EXPECT_GT(penalised.penalised_decisions, 0u);
  double max_l = 0.0;
  for (std::uint32_t s = 0; s < penalised.tables.num_states(); ++s)
    for (learner::ActionId a = 0; a < penalised.tables.num_actions(); ++a)
      max_l = std::max(max_l, penalised.tables.l(s, a));
  EXPECT_GT(max_l, 1.0);  // L grew above its start: (3) saw penalties
}

TEST(FollowingTraining, TrainerHeadwayOverrideChangesOnlyTheTrainer) {
  const auto drawn = following_population(load());
  const auto fixed = following_population(load({{"phases.train.time_headway_s", "0.8"}}));
  ASSERT_EQ(drawn.size(), fixed.size());
  EXPECT_EQ(fixed[0].driver.idm.time_headway_s, 0.8);
  EXPECT_NE(drawn[0].driver.idm.time_headway_s, 0.8);
  for (std::size_t i = 1; i < drawn.size(); ++i)
    EXPECT_EQ(fixed[i].driver.idm.time_headway_s, drawn[i].driver.idm.time_headway_s);
}

}  // namespace
}  // namespace satsim::runner
