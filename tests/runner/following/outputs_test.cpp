// The files of a car-following run (runner/following/outputs.h), by hand on a result made
// up here (no simulation): summary.json pooling subjects by their step counts and judging the
// workload margins, policy.csv's rows, policy.txt's picture, and the set of files.

#include "runner/following/outputs.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "learner/table_io.h"
#include "tests/runner/following/short_scenario.h"

namespace satsim::runner {
namespace {

using Json = nlohmann::ordered_json;

// The short scenario with the numbers these tests compute with written out, so that the
// expected text does not hang on the defaults: a 0.01 s step, the bins, the three forces.
config::FollowingScenario scenario() {
  config::FollowingScenario s = test::short_scenario({{"output.figures", "false"}});
  s.world.dt_s = 0.01;
  s.learner.sensors.headway_edges_s = {0.5, 0.8, 1.1, 1.5, 2.0, 2.5, 3.2, 4.5};
  s.learner.sensors.inverse_ttc_edges_per_s = {-0.3, -0.15, -0.07, -0.02, 0.02, 0.07, 0.15, 0.3};
  s.pedal.haptic_forces_N = {0.0, 7.5, 20.0};
  return s;
}

SegmentMetrics segment(std::uint64_t steps, std::uint64_t danger_steps, double effort_N, double reversal_per_s) {
  SegmentMetrics m;
  m.steps = steps;
  m.duration_s = static_cast<double>(steps) / 100.0;
  m.danger_steps = danger_steps;
  m.danger_fraction = static_cast<double>(danger_steps) / static_cast<double>(steps);
  m.workload_effort_N = effort_N;
  m.reversal_rate_per_s = reversal_per_s;
  return m;
}

SubjectResult subject(int index, const SegmentMetrics& haptic, const SegmentMetrics& passive) {
  SubjectResult sr;
  sr.profile.index = index;
  sr.haptic = haptic;
  sr.passive = passive;
  return sr;
}

// G/L tables of 81 states, 3 actions; the policy pushes in states 0 (small), 40 (small) and
// 80 (large); training visited row 0 of the picture (states 0..8) and state 80.
FollowingResult trained_result() {
  FollowingResult r;
  r.tables = learner::Tables(81, 3, learner::TableKind::GainLoss, 0.0);
  r.tables.g(0, 0) = 1;
  r.tables.g(0, 1) = 3;
  r.tables.l(0, 2) = 2;
  std::vector<learner::ActionId> actions(81, 0);
  actions[0] = 1;
  actions[40] = 1;
  actions[80] = 2;
  r.policy = learner::StatePolicy(actions);
  TrainingResult t;
  t.visits.assign(81, 0);
  for (int st = 0; st < 9; ++st) t.visits[static_cast<std::size_t>(st)] = 1;
  t.visits[0] = 5;
  t.visits[80] = 4000000000u;  // beyond 32 bits
  t.metrics.duration_s = 120;
  t.decisions = 300;
  t.rewarded_decisions = 200;
  t.penalised_decisions = 4;
  t.states_visited = 10;
  t.states_one_action_tried = 2;
  t.learner_seed = 99;
  t.log_csv = "the training log\n";
  r.training = t;
  return r;
}

TEST(FollowingSummaryJson, SubjectsArePooledByTheirStepCounts) {
  FollowingResult r = trained_result();
  // Subject 1 is better with the haptic pedal; subject 2 is never in danger (no reduction of its own).
  SubjectResult a = subject(1, segment(100, 10, 2.0, 0.5), segment(100, 30, 1.0, 0.4));
  a.haptic.collisions = 1;
  a.passive.collisions = 2;
  a.haptic.haptic_on_fraction = 0.5;
  a.haptic_first = true;
  a.profile.driver.foot.mode = car::FootMode::GiveWay;
  SubjectResult b = subject(2, segment(300, 0, 1.0, 0.1), segment(100, 0, 3.0, 0.2));
  b.haptic.haptic_on_fraction = 0.1;
  b.profile.driver.foot.mode = car::FootMode::Resist;
  b.profile.driver.idm.time_headway_s = 1.25;
  b.profile.driver.reaction_delay_s = 0.75;
  r.subjects = {a, b};
  r.wilcoxon = {1, 1.0, 0.0, 1.0, true};
  r.wall_seconds = 63;
  const Json j = Json::parse(following_summary_json(scenario(), r));
  EXPECT_EQ(j["subjects"], 2);
  // Danger: 10 of 400 haptic steps, 30 of 200 passive ones.
  EXPECT_DOUBLE_EQ(j["danger_fraction_haptic"].get<double>(), 0.025);
  EXPECT_DOUBLE_EQ(j["danger_fraction_passive"].get<double>(), 0.15);
  EXPECT_DOUBLE_EQ(j["danger_reduction"].get<double>(), 5.0 / 6.0);  // 1 - 0.025 / 0.15
  EXPECT_DOUBLE_EQ(j["danger_reduction_mean"].get<double>(), 2.0 / 3.0);  // subject 1's alone
  EXPECT_EQ(j["subjects_better"], 1);  // subject 2: 0 is not less than 0
  EXPECT_EQ(j["subjects_in_danger_passive"], 1);
  EXPECT_EQ(j["collisions_haptic"], 1);
  EXPECT_EQ(j["collisions_passive"], 2);
  // Step-weighted means: (2 x 100 + 1 x 300) / 400, (1 x 100 + 3 x 100) / 200, ...
  EXPECT_DOUBLE_EQ(j["workload_haptic"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j["workload_passive"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["reversal_rate_haptic"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["reversal_rate_passive"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j["haptic_on_fraction"].get<double>(), 0.2);  // (0.5 x 100 + 0.1 x 300) / 400
  EXPECT_EQ(j["workload_within_margin"], true);
  EXPECT_EQ(j["wilcoxon_n"], 1);
  EXPECT_EQ(j["wilcoxon_w_plus"], 1.0);
  EXPECT_EQ(j["policy_force_states"], 3);
  // 600 test steps of 0.01 s after 120 s of training, in 63 wall seconds.
  EXPECT_DOUBLE_EQ(j["test_sim_seconds"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(j["sim_seconds"].get<double>(), 126.0);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 2.0);

  ASSERT_EQ(j["per_subject"].size(), 2u);
  const Json& s1 = j["per_subject"][0];
  std::vector<std::string> keys;
  for (auto it = s1.begin(); it != s1.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"index", "haptic_first", "time_headway_s", "reaction_delay_s",
                                            "foot_mode", "danger_reduction", "haptic", "passive"}));
  EXPECT_EQ(s1["haptic_first"], true);
  EXPECT_EQ(s1["foot_mode"], "give_way");
  EXPECT_DOUBLE_EQ(s1["danger_reduction"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(s1["haptic"].dump(),
            R"({"duration_s":1.0,"danger_fraction":0.1,"collisions":1,"workload_effort_N":2.0,)"
            R"("reversal_rate_per_s":0.5,"workload_high_fraction":0.0,"impedance_N":0.0,"haptic_on_fraction":0.5,)"
            R"("reward_fraction":0.0,"mean_headway_s":0.0,"min_gap_m":0.0})");
  const Json& s2 = j["per_subject"][1];
  EXPECT_EQ(s2["index"], 2);
  EXPECT_EQ(s2["haptic_first"], false);
  EXPECT_EQ(s2["time_headway_s"], 1.25);
  EXPECT_EQ(s2["reaction_delay_s"], 0.75);
  EXPECT_EQ(s2["foot_mode"], "resist");
  EXPECT_TRUE(s2["danger_reduction"].is_null());
}

// summary.json of one subject whose segments have these efforts and reversal rates.
Json workload(double haptic_N, double passive_N, double haptic_per_s, double passive_per_s) {
  FollowingResult r = trained_result();
  r.subjects = {subject(1, segment(100, 0, haptic_N, haptic_per_s), segment(100, 0, passive_N, passive_per_s))};
  return Json::parse(following_summary_json(scenario(), r));
}

TEST(FollowingSummaryJson, WorkloadIsWithinTheMarginOnlyWhenBothIncreasesAre) {
  // Margins: max(0.1 x passive, 1 N) and max(0.1 x passive, 0.1 /s).
  Json j = workload(21.5, 20.0, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(j["effort_margin_N"].get<double>(), 2.0);  // the share, above 1 N
  EXPECT_DOUBLE_EQ(j["effort_increase_N"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["reversal_margin_per_s"].get<double>(), 0.1);  // the floor, above 0.05
  EXPECT_EQ(j["workload_within_margin"], true);
  EXPECT_EQ(workload(22.5, 20.0, 0.5, 0.5)["workload_within_margin"], false);  // 2.5 N more
  j = workload(2.5, 2.0, 0.65, 0.5);
  EXPECT_DOUBLE_EQ(j["effort_margin_N"].get<double>(), 1.0);  // the floor, above 0.2 N
  EXPECT_NEAR(j["reversal_increase_per_s"].get<double>(), 0.15, 1e-12);
  EXPECT_EQ(j["workload_within_margin"], false);  // effort within, reversals not
}

TEST(FollowingSummaryJson, UntestedRunsHaveNoComparisonAndTrainingKeysOnlyWhenTrained) {
  config::FollowingScenario s = scenario();
  s.phases.run = config::PhaseSpec::Run::Train;
  const FollowingResult trained = trained_result();
  Json j = Json::parse(following_summary_json(s, trained));
  EXPECT_EQ(j["phases"], "train");
  EXPECT_EQ(j["policy_source"], "trained");
  EXPECT_EQ(j["subjects"], 0);
  EXPECT_TRUE(j["danger_reduction"].is_null());
  EXPECT_TRUE(j["danger_reduction_mean"].is_null());
  EXPECT_TRUE(j["workload_within_margin"].is_null());
  EXPECT_EQ(j["train_decisions"], 300);
  EXPECT_EQ(j["train_rewarded_decisions"], 200);
  EXPECT_EQ(j["train_penalised_decisions"], 4);
  EXPECT_EQ(j["train_states_visited"], 10);
  EXPECT_EQ(j["train_states_one_action_tried"], 2);
  EXPECT_EQ(j["learner_seed"], 99);
  EXPECT_EQ(j["train_sim_seconds"], 120.0);
  EXPECT_EQ(j["real_time_factor"], 0.0);  // no wall time measured: not a division by zero

  s.phases.run = config::PhaseSpec::Run::Test;
  FollowingResult from_file = trained;
  from_file.training.reset();
  j = Json::parse(following_summary_json(s, from_file));
  EXPECT_EQ(j["phases"], "test");
  EXPECT_EQ(j["policy_source"], "file");
  EXPECT_EQ(j["train_sim_seconds"], 0.0);
  for (const char* k : {"train_decisions", "learner_seed", "train_collisions", "train_reward_fraction"})
    EXPECT_FALSE(j.contains(k)) << k;
  s.phases.run = config::PhaseSpec::Run::All;
  EXPECT_EQ(Json::parse(following_summary_json(s, from_file))["phases"], "all");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    v.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return v;
}

TEST(FollowingPolicyCsv, ARowPerStateWithItsBinsForceAndNormalisedTables) {
  const std::vector<std::string> rows = lines(policy_csv(scenario(), trained_result()));
  ASSERT_EQ(rows.size(), 82u);
  EXPECT_EQ(rows[0],
            "state,headway_bin,headway_s,inverse_ttc_bin,inverse_ttc_per_s,action,force_N,mu_A_0,mu_A_1,mu_A_2,"
            "mu_R_0,mu_R_1,mu_R_2,train_visits");
  // G (1, 3, 0) and L (0, 0, 2) normalised; the lowest bins are open below.
  EXPECT_EQ(rows[1], "0,0,< 0.50,0,< -0.30,1,7.5,0.250000,0.750000,0.000000,0.000000,0.000000,1.000000,5");
  // Zero rows normalise to uniform; "to" between the bounds, not a dash or a comma.
  EXPECT_EQ(rows[1 + 13],
            "13,1,0.50 to 0.80,4,-0.02 to 0.02,0,0,0.333333,0.333333,0.333333,0.333333,0.333333,0.333333,0");
  EXPECT_EQ(rows[1 + 80],
            "80,8,>= 4.50,8,>= 0.30,2,20,0.333333,0.333333,0.333333,0.333333,0.333333,0.333333,4000000000");
}

TEST(FollowingPolicyCsv, APolicyFromAFileHasNoVisits) {
  FollowingResult r = trained_result();
  r.training.reset();
  const std::vector<std::string> rows = lines(policy_csv(scenario(), r));
  ASSERT_EQ(rows.size(), 82u);
  EXPECT_EQ(rows[1], "0,0,< 0.50,0,< -0.30,1,7.5,0.250000,0.750000,0.000000,0.000000,0.000000,1.000000,0");
  EXPECT_EQ(rows[1 + 80].substr(rows[1 + 80].rfind(',')), ",0");
}

const std::string kPictureTop =
    "Test policy (Section 5.2): '.' no force, 's' small, 'L' large; '*' marks states never visited in training.\n"
    "Rows: time headway bins; columns: inverse time-to-contact bins (closing to the right).\n\n"
    "headway \\ iTTC  0 1 2 3 4 5 6 7 8\n";
const std::string kPictureBottom =
    "\niTTC bins (1/s): 0 < -0.30;  1 -0.30 to -0.15;  2 -0.15 to -0.07;  3 -0.07 to -0.02;  4 -0.02 to 0.02;  "
    "5 0.02 to 0.07;  6 0.07 to 0.15;  7 0.15 to 0.30;  8 >= 0.30\n";

TEST(FollowingPolicyTxt, NineByNinePictureStarringUnvisitedStatesWithoutForce) {
  // Each row: its headway range padded to 12, the bin, then a cell per inverse-TTC bin.
  EXPECT_EQ(policy_txt(scenario(), trained_result()),
            kPictureTop +
                "< 0.5       " " 0 " " s . . . . . . . .\n"
                "0.5 to 0.8  " " 1 " " * * * * * * * * *\n"
                "0.8 to 1.1  " " 2 " " * * * * * * * * *\n"
                "1.1 to 1.5  " " 3 " " * * * * * * * * *\n"
                "1.5 to 2.0  " " 4 " " * * * * s * * * *\n"  // unvisited, but it pushes: its letter
                "2.0 to 2.5  " " 5 " " * * * * * * * * *\n"
                "2.5 to 3.2  " " 6 " " * * * * * * * * *\n"
                "3.2 to 4.5  " " 7 " " * * * * * * * * *\n"
                ">= 4.5      " " 8 " " * * * * * * * * L\n" +
                kPictureBottom);
}

TEST(FollowingPolicyTxt, APolicyFromAFileHasNoVisitsToStar) {
  FollowingResult r = trained_result();
  r.training.reset();
  const std::string txt = policy_txt(scenario(), r);
  EXPECT_EQ(txt.find('*', kPictureTop.size()), std::string::npos) << txt;
  EXPECT_NE(txt.find("0.5 to 0.8  " " 1 " " . . . . . . . . .\n"), std::string::npos) << txt;
}

std::vector<std::string> names(const OutputSet& out) {
  std::vector<std::string> v;
  for (const auto& [name, bytes] : out.files()) v.push_back(name);
  return v;
}

TEST(FollowingOutputsSet, TheFilesOfARunWithLogsNamedByTheSubjectsIndex) {
  const config::FollowingScenario s = scenario();
  FollowingResult r = trained_result();
  r.table_header.seed = 1234;
  SubjectResult a = subject(1, segment(100, 0, 1, 0), segment(100, 0, 1, 0));
  SubjectResult b = subject(12, segment(100, 0, 1, 0), segment(100, 0, 1, 0));
  a.haptic_log = "h1\n", a.passive_log = "p1\n";
  b.haptic_log = "h12\n", b.passive_log = "p12\n";
  r.subjects = {a, b};
  const OutputSet out = following_outputs(s, r);
  EXPECT_EQ(names(out), (std::vector<std::string>{"logs/subject_01_haptic.csv", "logs/subject_01_passive.csv",
                                                  "logs/subject_12_haptic.csv", "logs/subject_12_passive.csv",
                                                  "logs/train.csv", "policy.csv", "policy.txt", "population.csv",
                                                  "report.md", "scenario.toml", "summary.json",
                                                  "tables/pedal.tables"}));
  EXPECT_EQ(out.files().at("logs/subject_12_passive.csv"), "p12\n");
  EXPECT_EQ(out.files().at("logs/subject_01_haptic.csv"), "h1\n");
  EXPECT_EQ(out.files().at("logs/train.csv"), "the training log\n");
  EXPECT_EQ(out.files().at("summary.json"), following_summary_json(s, r));
  EXPECT_EQ(learner::parse_tables(out.files().at("tables/pedal.tables"), "pedal").header.seed, 1234u);
  EXPECT_EQ(out.files().at("scenario.toml"), config::effective_scenario_toml(config::ScenarioSpec{s}));
}

TEST(FollowingOutputsSet, NoSegmentLogsWhenOffAndNoTrainingLogForAPolicyFile) {
  config::FollowingScenario s = scenario();
  s.output.segment_logs = false;
  FollowingResult r = trained_result();
  r.subjects = {subject(1, segment(100, 0, 1, 0), segment(100, 0, 1, 0))};
  r.training.reset();
  EXPECT_EQ(names(following_outputs(s, r)),
            (std::vector<std::string>{"policy.csv", "policy.txt", "population.csv", "report.md", "scenario.toml",
                                      "summary.json", "tables/pedal.tables"}));
}

}  // namespace
}  // namespace satsim::runner
