// config/following_fields.h: each table's keys are unique (over all the lists it reads, and
// the keys read beside them), each key fills its own member and has a doc, every default is
// inside its range, and a few keys' unit, default and range by hand. That every end of a
// range loads is tests/config/fields_test.cpp's.
#include "config/following_fields.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/number_text.h"
#include "tests/support/field_lists.h"

namespace satsim::config {
namespace {

using Problems = std::vector<std::string>;

TEST(FollowingFields, NoTableReadsAKeyTwice) {
  using test::keys_of, test::repeated_keys;
  std::vector<std::string_view> draws;
  for (const DrawField& f : kPopulationDrawFields) draws.push_back(f.key);
  // The glances' keys: the list's suffixes after each prefix, but the eyes-off median (a population draw).
  std::vector<std::string> glance_text;
  for (const std::string prefix : {"eyes_off", "eyes_on"})
    for (const auto& f : kLognormalFields)
      if (prefix + std::string(f.key) != "eyes_off_median_s") glance_text.push_back(prefix + std::string(f.key));
  const std::vector<std::string_view> glances(glance_text.begin(), glance_text.end());
  // The keys read beside the lists, as the header's comments name them (spelt as in
  // config/following_keys.cpp).
  EXPECT_EQ(repeated_keys({keys_of(kSimulationFields), {"dt_s", "physics_hz"}}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kRoadFields), {"on_collision"}}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kVehicleFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kLeadFields), {"profile", "times_s", "speeds_mps", "trace_file"}}), Problems{});
  for (const auto& keys : {keys_of(kRandomBrakingFields), keys_of(kSinusoidFields), keys_of(kStopAndGoFields),
                           keys_of(kLeadControllerFields), keys_of(kTrainPhaseFields), keys_of(kTestPhaseFields),
                           keys_of(kFollowingOutputFields)})
    EXPECT_EQ(repeated_keys({keys}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kIdmFields), keys_of(kSyntheticDriverFields)}), Problems{});
  EXPECT_EQ(repeated_keys({draws, keys_of(kPopulationShareFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kHapticAlertFields), glances}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kScriptedDriverFields), keys_of(kTrackingFootFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kPedalFields), {"haptic_forces_N"}}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kFollowingLearnerParamFields), keys_of(kDecisionFields),
                           {"alpha", "algorithm", "seed", "headway_edges_s", "inverse_ttc_edges_per_s"}}),
            Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kComfortFields), keys_of(kReinforcerFields)}), Problems{});
  EXPECT_EQ(repeated_keys({keys_of(kRenderFields), {"camera"}}), Problems{});
}

// The defaults are the structs' own (the reader changes only alpha's schedule, no listed key).
TEST(FollowingFields, EachKeyFillsItsOwnMemberAndEveryDefaultIsInsideItsRange) {
  const FollowingScenario s;
  Problems problems;
  const auto check = [&](const auto& defaults, const auto& fields) {
    const Problems p = test::member_and_doc_problems(fields);
    problems.insert(problems.end(), p.begin(), p.end());
    if (const std::string e = test::defaults_read_back(defaults, fields); e != test::kNoError) problems.push_back(e);
  };
  check(s.simulation, kSimulationFields);
  check(s.world, kRoadFields);
  check(s.vehicles.lead, kVehicleFields);
  check(s.vehicles.ego, kVehicleFields);
  check(static_cast<const car::LeadProfileSpec&>(s.lead), kLeadFields);
  check(s.lead.random_braking, kRandomBrakingFields);
  check(s.lead.sinusoid, kSinusoidFields);
  check(s.lead.stop_and_go, kStopAndGoFields);
  check(s.lead.controller, kLeadControllerFields);
  check(s.drivers.synthetic.idm, kIdmFields);
  check(s.drivers.synthetic, kSyntheticDriverFields);
  check(s.drivers.population, kPopulationShareFields);
  check(s.drivers.distraction.alert, kHapticAlertFields);
  check(s.drivers.distraction.eyes_off, kLognormalFields);
  check(s.drivers.distraction.eyes_on, kLognormalFields);
  check(s.drivers.scripted, kScriptedDriverFields);
  check(s.drivers.scripted.tracking_foot, kTrackingFootFields);
  check(s.pedal, kPedalFields);
  check(s.learner.params, kFollowingLearnerParamFields);
  check(s.learner, kDecisionFields);
  check(s.phases.train, kTrainPhaseFields);
  check(s.phases, kTestPhaseFields);
  check(s.reward.comfort, kComfortFields);
  check(s.reward, kReinforcerFields);
  check(s.output, kFollowingOutputFields);
  check(s.render, kRenderFields);
  EXPECT_EQ(problems, Problems{});
}

// A population draw's default [lo, hi]: both ends inside the key's range (as the reader
// checks a given list), lo <= hi.
TEST(FollowingFields, EveryDrawsDefaultIsAnIntervalInsideItsRange) {
  const car::PopulationParams p;
  std::string text;
  for (const DrawField& f : kPopulationDrawFields) {
    const car::UniformRange d = p.*f.member;
    EXPECT_LE(d.lo, d.hi) << f.key;
    text += std::string(f.key) + " = [" + shortest_number(d.lo) + ", " + shortest_number(d.hi) + "]\n";
  }
  const Document doc = parse_document(text, "draws.toml");
  Section root = root_section(doc);
  for (const DrawField& f : kPopulationDrawFields)
    EXPECT_EQ(test::input_error_of([&] { root.number_list(f.key, {}, f.range); }), test::kNoError);
}

// Unit | default | range, the defaults read off the structs' definitions.
TEST(FollowingFields, KeysByHand) {
  using test::field, test::field_summary;
  const FollowingScenario s;
  EXPECT_EQ(field_summary(s.pedal, field(kPedalFields, "travel_m")), "m | 0.06 | (0, 0.5]");
  EXPECT_EQ(field_summary(s.pedal, field(kPedalFields, "substeps")), "count | 4 | [1, 64]");
  EXPECT_EQ(field_summary(s.learner, field(kDecisionFields, "train_hold_s")), "s | 0.66 | [0, 60]");
  EXPECT_EQ(field_summary(s.learner, field(kDecisionFields, "max_hold_s")), "s | 3 | [0, 3600]");
  EXPECT_EQ(field_summary(s.phases, field(kTestPhaseFields, "subjects")), "count | 12 | [1, 1000]");
  EXPECT_EQ(field_summary(s.reward, field(kReinforcerFields, "danger_penalty")), "reinforcer | 0 | [0, 1000000]");
  EXPECT_EQ(field_summary(s.render, field(kRenderFields, "enabled")), "bool | false");
  // The reader and the key table skip the first glance field for the eyes-off glance, whose
  // median is each driver's draw: it must be the median.
  EXPECT_EQ(kLognormalFields[0].key, "_median_s");
  const DrawField& headway = kPopulationDrawFields[3];
  EXPECT_EQ(headway.key, "time_headway_s");
  EXPECT_EQ(range_text(headway.range), "[0.1, 5]");
  const car::UniformRange d = s.drivers.population.*headway.member;
  EXPECT_EQ(d.lo, 1.0);
  EXPECT_EQ(d.hi, 2.2);
}

TEST(FollowingFields, LearnerKeysHaveTheLearnersOwnRanges) {
  // One range per key: what the scenario reader admits, learner::check_params admits too,
  // and nothing more (caution_q and initial_value once differed between the two).
  EXPECT_EQ(test::learner_range_problems(kFollowingLearnerParamFields), std::vector<std::string>{});
}

}  // namespace
}  // namespace satsim::config
