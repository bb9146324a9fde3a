#include "runner/following/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "runner/following/outputs.h"
#include "tests/runner/following/short_scenario.h"
#include "sim/car/step_log.h"

namespace satsim::runner {
namespace {

// The shared short run (tests/runner/following/short_scenario.h) with two subjects, every
// physics step logged.
config::FollowingScenario short_run(std::vector<config::Override> ov = {}) {
  ov.insert(ov.begin(), {{"phases.test.subjects", "2"}, {"output.log_rate_hz", "0"}});
  return test::short_scenario(ov);
}

config::FollowingScenario load(const std::string& text) {
  return std::get<config::FollowingScenario>(config::load_scenario_text(text, "other.toml", test::kScenarios).spec);
}

OutputSet run(const config::FollowingScenario& s, int threads) {
  FollowingOptions o;
  o.threads = threads;
  return following_outputs(s, run_following(s, o));
}

// summary.json without its wall-clock fields.
nlohmann::json timeless(const std::string& summary) {
  nlohmann::json j = nlohmann::json::parse(summary);
  for (const char* k : kTimingKeys) j.erase(k);
  return j;
}

void expect_same_outputs(const OutputSet& a, const OutputSet& b) {
  ASSERT_EQ(a.files().size(), b.files().size());
  for (const auto& [name, bytes] : a.files()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(b.contains(name));
    if (name == "summary.json")
      EXPECT_EQ(timeless(bytes), timeless(b.files().at(name)));
    else
      EXPECT_TRUE(bytes == b.files().at(name));
  }
}

// The suite's scenario and run, made once, on first use.
class FollowingRun : public test::ScenarioSuite<[] { return short_run(); }> {
 protected:
  static const OutputSet& outputs() {
    static const OutputSet kept(run(scenario(), 1));
    return kept;
  }
};

TEST_F(FollowingRun, WritesEveryOutput) {
  for (const char* f : {"summary.json", "policy.csv", "policy.txt", "tables/pedal.tables", "population.csv",
                        "logs/train.csv", "logs/subject_01_haptic.csv", "logs/subject_01_passive.csv",
                        "logs/subject_02_haptic.csv", "logs/subject_02_passive.csv", "scenario.toml"})
    EXPECT_TRUE(outputs().contains(f)) << f;
}

TEST_F(FollowingRun, SummaryHasTheDocumentedKeysAndSaneValues) {
  const auto j = nlohmann::json::parse(outputs().files().at("summary.json"));
  for (const char* k : {"danger_fraction_haptic", "danger_fraction_passive", "danger_reduction", "collisions_haptic",
                        "collisions_passive", "workload_haptic", "workload_passive", "train_sim_seconds",
                        "wall_seconds", "real_time_factor", "seed", "per_subject", "wilcoxon_p",
                        "subjects_better", "haptic_on_fraction"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["train_sim_seconds"].get<double>(), 120.0);
  EXPECT_EQ(j["test_sim_seconds"].get<double>(), 2 * 2 * 30.0);
  for (const char* k : {"danger_fraction_haptic", "danger_fraction_passive", "haptic_on_fraction", "wilcoxon_p"}) {
    EXPECT_GE(j[k].get<double>(), 0.0) << k;
    EXPECT_LE(j[k].get<double>(), 1.0) << k;
  }
  EXPECT_GT(j["haptic_on_fraction"].get<double>(), 0.0);
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
  ASSERT_EQ(j["per_subject"].size(), 2u);
  for (const auto& s : j["per_subject"]) {
    EXPECT_GE(s["index"].get<int>(), 1);  // member 0 trains and is never a subject
    EXPECT_EQ(s["haptic"]["duration_s"].get<double>(), 30.0);
    EXPECT_EQ(s["passive"]["haptic_on_fraction"].get<double>(), 0.0);
  }
}

TEST_F(FollowingRun, LogsHoldEachDecisionForTheMinimumTime) {
  // Every physics step is logged; a run of one action lasts at least the hold (80 steps of
  // 1/120 s for 0.66 s in training, 30 for 0.25 s in testing), except the segment's last.
  auto check = [](const std::string& name, std::size_t min_steps) {
    const auto rows = car::parse_step_csv(outputs().files().at(name), name);
    std::size_t run = 1, shortest = rows.size();
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i].action == rows[i - 1].action) {
        ++run;
      } else {
        shortest = std::min(shortest, run);
        run = 1;
      }
    }
    EXPECT_GE(shortest, min_steps) << name;
  };
  check("logs/train.csv", 80);
  check("logs/subject_01_haptic.csv", 30);
  const auto train = car::parse_step_csv(outputs().files().at("logs/train.csv"), "train");
  EXPECT_EQ(train.size(), 120u * 120u);
}

TEST_F(FollowingRun, SameBytesOnASecondRunAndOnTwoThreads) {
  expect_same_outputs(outputs(), run(scenario(), 1));
  expect_same_outputs(outputs(), run(scenario(), 2));
}

TEST_F(FollowingRun, EffectiveScenarioAloneRepeatsTheRun) {
  const std::string effective = outputs().files().at("scenario.toml");
  const auto again = std::get<config::FollowingScenario>(
      config::load_scenario_text(effective, "scenario.toml", "/nonexistent").spec);
  expect_same_outputs(outputs(), run(again, 2));
}

TEST_F(FollowingRun, SavedPolicyFileReproducesTheTest) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "satsim_following_run_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path tables = dir / "pedal.tables";
  write_file_atomic(tables, outputs().files().at("tables/pedal.tables"));
  const auto s = short_run({{"phases.run", "test"}, {"phases.policy", "\"" + tables.string() + "\""}});
  const OutputSet tested = run(s, 2);
  EXPECT_FALSE(tested.contains("logs/train.csv"));
  // The subjects' seeds do not depend on training, so the same tables give the same test.
  for (const char* f : {"tables/pedal.tables", "logs/subject_01_haptic.csv", "logs/subject_02_passive.csv"})
    EXPECT_TRUE(tested.files().at(f) == outputs().files().at(f)) << f;
  const auto a = nlohmann::json::parse(outputs().files().at("summary.json"));
  const auto b = nlohmann::json::parse(tested.files().at("summary.json"));
  EXPECT_EQ(a["per_subject"], b["per_subject"]);
  EXPECT_EQ(b["policy_source"], "file");
  std::filesystem::remove_all(dir);
}

// Hard lead braking behind a close, slow, distracted trainer: collisions happen in training,
// each one ends its decision with the penalty, and the scene goes on 30 m behind the lead.
TEST(FollowingTraining, EveryCollisionEndsAPenalisedDecision) {
  const auto s = load(R"(mode = "car_following"
seed = 5
[simulation]
train_duration_s = 120
[lead.random_braking]
interval_min_s = 4
interval_max_s = 8
decel_min_mps2 = 7
decel_max_mps2 = 8
duration_min_s = 3
duration_max_s = 4
[drivers.population]
time_headway_s = [0.8, 0.8]
reaction_delay_s = [1.3, 1.3]
[phases]
run = "train"
[phases.train]
distracted = true
[output]
log_rate_hz = 0
)");
  const TrainingResult t = train_pedal(s, following_population(s)[0]);
  EXPECT_EQ(t.metrics.collisions, 3u);  // pinned from the run (deterministic for the seed)
  EXPECT_EQ(t.penalised_decisions, t.metrics.collisions);
  const auto rows = car::parse_step_csv(t.log_csv, "train");
  std::size_t contact_rows = 0;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (rows[i].collision == 0) continue;
    ++contact_rows;
    EXPECT_NEAR(rows[i + 1].gap_m, 30.0, 1.0);  // reset_gap_m
  }
  EXPECT_EQ(contact_rows, t.metrics.collisions);
}

TEST(FollowingRunErrors, PolicyFileMustBeACarFollowingTable) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "satsim_following_bad_policy";
  std::filesystem::create_directories(dir);
  const std::filesystem::path bad = dir / "grid.tables";
  learner::TableFileHeader h;
  write_file_atomic(bad, learner::format_tables(h, learner::Tables(16, 4, learner::TableKind::GainLoss, 1.0)));
  const auto s = short_run({{"phases.run", "test"}, {"phases.policy", "\"" + bad.string() + "\""}});
  try {
    (void)run_following(s, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ": phases.policy: needs G/L tables of 81 states and 3 actions "
                                                    "(a car-following table file)");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace satsim::runner

namespace satsim::runner {
namespace {

TEST(FollowingPictures, RenderDrawsTheFirstSubjectsSegmentsAndNoOthers) {
  const auto s = short_run({{"render.enabled", "true"}, {"render.every_s", "10"}, {"render.subjects", "1"}});
  const OutputSet out = run(s, 1);
  // 30 s segments logged at every step (records at 1/120 s .. 30 s) with a snapshot every
  // 10 s: at the first record and at 10, 20 and 30 s (plus events), one filmstrip each.
  for (const char* condition : {"haptic", "passive"}) {
    const std::string dir = std::string("pictures/subject_01_") + condition + "/";
    EXPECT_TRUE(out.contains(dir + "filmstrip_seg000.png")) << dir;
    int periodic = 0;
    for (const auto& [name, bytes] : out.files())
      if (name.rfind(dir + "snap_t", 0) == 0 && name.find('_', dir.size() + 6) == std::string::npos) ++periodic;
    EXPECT_EQ(periodic, 4) << dir;
  }
  for (const auto& [name, bytes] : out.files()) EXPECT_EQ(name.find("pictures/subject_02"), std::string::npos);
  // Pictures are a function of the log: a second run draws the same bytes.
  const OutputSet again = run(s, 2);
  EXPECT_TRUE(out.files().at("pictures/subject_01_haptic/filmstrip_seg000.png") ==
              again.files().at("pictures/subject_01_haptic/filmstrip_seg000.png"));
}

}  // namespace
}  // namespace satsim::runner
