// config/gridworld_fields.h: each table's keys are unique (with the keys read beside its
// list), each key fills its own member and has a doc, every default is inside its range,
// and a few keys' unit, default and range by hand. That every end of a range loads is
// tests/config/fields_test.cpp's.
#include "config/gridworld_fields.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/field_lists.h"

namespace satsim::config {
namespace {

using Problems = std::vector<std::string>;

TEST(GridworldFields, NoTableReadsAKeyTwice) {
  using test::keys_of, test::repeated_keys;
  // The keys read beside the lists, as the header names them: the map, the algorithms, alpha, output.tables.
  EXPECT_EQ(repeated_keys({keys_of(kGridWorldFields), {"map", "map_text"}}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kRandomWorldFields), keys_of(kRandomWorldCountFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kCorridorWorldFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kGridRewardFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kGridLearnerFields), {"algorithm", "algorithms", "alpha"}}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kGridExperimentFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kGridOutputFields), {"tables"}}), Problems{});
}

TEST(GridworldFields, EachKeyFillsItsOwnMemberAndSaysWhatItMeans) {
  using test::member_and_doc_problems;
  EXPECT_EQ(member_and_doc_problems(kGridWorldFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kRandomWorldFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kRandomWorldCountFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kCorridorWorldFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kGridRewardFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kGridLearnerFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kGridExperimentFields), Problems{});
  EXPECT_EQ(member_and_doc_problems(kGridOutputFields), Problems{});
}

// The defaults are the structs' own, as scenarios/README.md's table shows them.
TEST(GridworldFields, EveryDefaultIsInsideItsRange) {
  using test::defaults_read_back, test::kNoError;
  const GridScenario s;
  EXPECT_EQ(defaults_read_back(s, kGridWorldFields), kNoError);
  EXPECT_EQ(defaults_read_back(s.random, kRandomWorldFields), kNoError);
  EXPECT_EQ(defaults_read_back(s, kRandomWorldCountFields), kNoError);
  EXPECT_EQ(defaults_read_back(grid::CorridorWorldSpec{}, kCorridorWorldFields), kNoError);
  EXPECT_EQ(defaults_read_back(s.rewards, kGridRewardFields), kNoError);
  EXPECT_EQ(defaults_read_back(s.learner, kGridLearnerFields), kNoError);
  EXPECT_EQ(defaults_read_back(s.experiment, kGridExperimentFields), kNoError);
  EXPECT_EQ(defaults_read_back(s, kGridOutputFields), kNoError);
}

// Unit | default | range, the defaults read off the structs' definitions.
TEST(GridworldFields, KeysByHand) {
  using test::field, test::field_summary;
  const GridScenario s;
  EXPECT_EQ(field_summary(s, field(kGridWorldFields, "rc")), "probability | 0.9 | (0, 1]");
  EXPECT_EQ(field_summary(s.random, field(kRandomWorldFields, "obstacles")), "cells | 20 | [0, 1048576]");
  EXPECT_EQ(field_summary(grid::CorridorWorldSpec{}, field(kCorridorWorldFields, "jag_cells")), "cells | 1 | [0, 512]");
  EXPECT_EQ(field_summary(s.rewards, field(kGridRewardFields, "collision")), "reinforcer | -1 | [-1000000000, 0]");
  EXPECT_EQ(field_summary(s.learner, field(kGridLearnerFields, "greedy_probability")), "probability | 0.925 | (0, 1]");
  // kSafetyStepCap (config/gridworld_scenario.h), 10^6 steps.
  EXPECT_EQ(field_summary(s.experiment, field(kGridExperimentFields, "learning_step_cap")),
            "steps | 1000000 | [1, 1000000000]");
  EXPECT_EQ(field_summary(s.experiment, field(kGridExperimentFields, "test_every")), "epochs | 100 | [1, 100000000]");
  EXPECT_EQ(field_summary(s, field(kGridOutputFields, "pictures")), "bool | true");
}

TEST(GridworldFields, LearnerKeysHaveTheLearnersOwnRanges) {
  // One range per key: what the scenario reader admits, learner::check_params admits too,
  // and nothing more (caution_q and initial_value once differed between the two).
  EXPECT_EQ(test::learner_range_problems(kGridLearnerFields), std::vector<std::string>{});
}

}  // namespace
}  // namespace satsim::config
