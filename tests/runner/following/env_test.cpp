// The scenario's pedal environments (runner/following/env.h): every model parameter reaches
// the environment as the scenario file gave it (the haptic forces, bins, comfort thresholds,
// reinforcers, danger threshold, holds and durations), and the seeds are the documented ones.

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "config/scenario.h"
#include "core/rng.h"
#include "runner/following/env.h"
#include "runner/following/experiment.h"

namespace satsim::runner {
namespace {

config::FollowingScenario scenario(const std::string& extra) {
  const std::string text = "mode = \"car_following\"\nseed = 7\n" + extra;
  return std::get<config::FollowingScenario>(
      config::load_scenario_text(text, "env.toml", SATSIM_SOURCE_DIR "/scenarios", {}).spec);
}

const std::string kKeys =
    "[simulation]\ntrain_duration_s = 120\ntest_duration_s = 90\n"
    "[pedal]\nhaptic_forces_N = [0, 7.5, 31]\n"
    "[learner]\ntrain_hold_s = 0.8\ntest_hold_s = 0.3\nmax_hold_s = 2.5\n"
    "headway_edges_s = [0.4, 0.8, 1.1, 1.5, 2.0, 2.5, 3.2, 5.0]\n"
    "[phases.train]\ndistracted = true\n"
    "[phases.test]\ndanger_headway_s = 0.9\ndistracted = false\n"
    "[reward]\neffort_low_N = 4.5\nreward = 2\ncollision_penalty = 3\ndanger_penalty = 0.25\n";

TEST(PedalEnvModels, TheScenarioKeysReachTheModelUnchanged) {
  const config::FollowingScenario s = scenario(kKeys);
  const auto population = following_population(s);
  const car::PedalEnvModel train = training_env_model(s, population[0]);
  const car::PedalEnvModel test = test_env_model(s, population[1], "subject 1, haptic segment");
  for (const car::PedalEnvModel* m : {&train, &test}) {
    EXPECT_EQ(m->scene.pedal.haptic_forces_N[1], 7.5);
    EXPECT_EQ(m->scene.pedal.haptic_forces_N[2], 31.0);
    EXPECT_EQ(m->scene.sensors.headway_edges_s.front(), 0.4);
    EXPECT_EQ(m->scene.sensors.headway_edges_s.back(), 5.0);
    EXPECT_EQ(m->scene.comfort.effort_low_N, 4.5);
    EXPECT_EQ(m->reward.reward, 2.0);
    EXPECT_EQ(m->reward.collision_penalty, 3.0);
    EXPECT_EQ(m->reward.danger_penalty, 0.25);
    EXPECT_EQ(m->reward.danger_headway_s, 0.9);
    EXPECT_EQ(m->hold.max_s, 2.5);
  }
  EXPECT_EQ(train.duration_s, 120.0);
  EXPECT_EQ(train.hold.min_s, 0.8);
  EXPECT_TRUE(train.scene.distraction.enabled);  // phases.train.distracted
  EXPECT_EQ(train.label, "training");
  EXPECT_EQ(test.duration_s, 90.0);
  EXPECT_EQ(test.hold.min_s, 0.3);
  EXPECT_FALSE(test.scene.distraction.enabled);  // phases.test.distracted
  EXPECT_EQ(test.label, "subject 1, haptic segment");
  // Each driver brings its own glances and its own car-following draws.
  EXPECT_EQ(test.scene.distraction.eyes_off.median_s, population[1].distraction.eyes_off.median_s);
  ASSERT_TRUE(std::holds_alternative<car::SyntheticDriverParams>(test.driver));
  EXPECT_EQ(std::get<car::SyntheticDriverParams>(test.driver).idm.time_headway_s,
            population[1].driver.idm.time_headway_s);
}

TEST(PedalEnvModels, SeedsAreTheDocumentedSubStreams) {
  const config::FollowingScenario common = scenario("");
  const auto population = following_population(common);
  const car::DriverProfile& subject = population[3];
  ASSERT_EQ(subject.index, 3);
  const car::PedalSeeds train = training_seeds(common, population[0]);
  EXPECT_EQ(train.sim, derive_named_seed(population[0].seed, "train"));
  EXPECT_EQ(train.lead, derive_named_seed(7, "lead_train"));
  // Common seeds (the default): both of a subject's segments see position 0's draws.
  for (int k : {0, 1}) {
    EXPECT_EQ(test_seeds(common, subject, k).sim, derive_named_seed(subject.seed, "segment", 0));
    EXPECT_EQ(test_seeds(common, subject, k).lead, derive_named_seed(7, "lead_segment", 2 * 3));
  }
  const config::FollowingScenario apart = scenario("[phases.test]\ncommon_seeds = false\n");
  EXPECT_EQ(test_seeds(apart, subject, 1).sim, derive_named_seed(subject.seed, "segment", 1));
  EXPECT_EQ(test_seeds(apart, subject, 1).lead, derive_named_seed(7, "lead_segment", 2 * 3 + 1));
  // The order: one bernoulli(0.5) draw of the subject's "order" stream.
  Rng rng(derive_named_seed(7, "order", 3));
  EXPECT_EQ(haptic_first(common, subject), rng.bernoulli(0.5));
}

}  // namespace
}  // namespace satsim::runner
