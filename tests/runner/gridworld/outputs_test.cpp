// The files of a gridworld run (runner/gridworld/outputs.h), by hand: curve.csv from the pooled
// curve, summary.json's fields in order, and the whole set of files with each learner's tables
// named and seeded by its world and index.

#include "runner/gridworld/outputs.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "config/scenario.h"
#include "learner/table_io.h"
#include "tests/runner/gridworld/tiny_scenario.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

using test::tiny_greedy;
using test::tiny_satisficing;
using test::tiny_scenario;

const std::string kCurveHeader =
    "algorithm,epoch,path_length_mean,path_length_sd,path_length_ci95,collisions_mean,collisions_sd,"
    "collisions_ci95,reached_fraction,exploration_set_mean\n";

TEST(GridworldOutputs, CurveCsvIsThePooledCurveARowPerAlgorithmAndTestPointInOrder) {
  AlgorithmResult a, b;
  a.algorithm = learner::Algorithm::Satisficing;
  a.curve.push_back({100, 20.5, 1, 2, 0.5, 0.1, 0.2, 1, 1.5});
  a.curve.push_back({200, 10, 0, 0, 0, 0, 0, 1, 1.25});
  // A world's own curve is not curve.csv's: only the pooled one is written.
  a.worlds.push_back({0, 1, 2, {{100, 99, 9, 9, 9, 9, 9, 0, 4}}, 0, 0, -1});
  b.algorithm = learner::Algorithm::Greedy;
  b.curve.push_back({100, 30, 3, 6, 0.25, 0.5, 1, 0, 1});
  EXPECT_EQ(curve_csv({a, b}), kCurveHeader +
                                   "satisficing,100,20.5,1,2,0.5,0.1,0.2,1,1.5\n"
                                   "satisficing,200,10,0,0,0,0,0,1,1.25\n"
                                   "greedy,100,30,3,6,0.25,0.5,1,0,1\n");
}

TEST(GridworldOutputs, CsvsOfNoResultsAreTheHeaderAlone) {
  EXPECT_EQ(curve_csv({}), kCurveHeader);
  EXPECT_EQ(worlds_csv({}),
            "algorithm,world,obstacles,shortest_path,steady_path_length,steady_collisions,convergence_epoch\n");
}

TEST(GridworldSummaryJson, RootKeysInOrderWithTheScenariosValues) {
  const config::GridScenario s = tiny_scenario();
  const std::string text = gridworld_summary_json(s, {tiny_satisficing()});
  EXPECT_EQ(text.rfind("{\n  \"mode\": \"gridworld\",\n  \"satsim\": {", 0), 0u) << text;  // indented by two
  EXPECT_EQ(text.back(), '\n');
  auto j = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"mode", "satsim", "scenario", "seed", "rc", "gamma", "learners", "worlds",
                                            "epochs", "goal_reached_threshold", "algorithms"}));
  EXPECT_EQ(j["algorithms"].size(), 1u);
  // Every other root value is the scenario's (satsim is the build that wrote it: runner/output/made_by.h).
  j.erase("satsim");
  j.erase("algorithms");
  EXPECT_EQ(j.dump(), R"({"mode":"gridworld","scenario":"tiny","seed":3,"rc":0.8,"gamma":0.9,"learners":2,)"
                      R"("worlds":1,"epochs":200,"goal_reached_threshold":0.5})");
}

TEST(GridworldSummaryJson, AnAlgorithmsObjectHoldsItsResultsAndTheScenariosSettingsInOrder) {
  const auto j =
      nlohmann::ordered_json::parse(gridworld_summary_json(tiny_scenario(), {tiny_satisficing(), tiny_greedy()}));
  ASSERT_EQ(j["algorithms"].size(), 2u);
  // Whole-valued doubles keep their ".0"; counts are integers; the learning-epoch cap is renamed.
  EXPECT_EQ(j["algorithms"][0].dump(),
            R"({"algorithm":"satisficing","rc":0.8,"gamma":0.9,"learners":2,"worlds":1,"epochs":200,)"
            R"("steady_path_length":12.5,"steady_collisions":0.25,"steady_path_length_ci95":1.5,)"
            R"("steady_collisions_ci95":0.125,"steady_reached_fraction":0.75,"convergence_epoch":150.0,)"
            R"("converged_to":"goal","worlds_converged":1,"env_steps":4321,"capped_learning_epochs":2,)"
            R"("test_trials":8,"capped_test_trials":1,"wall_seconds":0.5,"seed":3})");
  EXPECT_EQ(j["algorithms"][1].dump(),
            R"({"algorithm":"greedy","rc":0.8,"gamma":0.9,"learners":2,"worlds":1,"epochs":200,)"
            R"("steady_path_length":40.0,"steady_collisions":0.0,"steady_path_length_ci95":0.0,)"
            R"("steady_collisions_ci95":0.0,"steady_reached_fraction":0.05,"convergence_epoch":null,)"
            R"("converged_to":null,"worlds_converged":0,"env_steps":0,"capped_learning_epochs":0,)"
            R"("test_trials":0,"capped_test_trials":0,"wall_seconds":0.0,"seed":3})");
}

TEST(GridworldSummaryJson, WorldsCountsTheRandomWorldsAndIsOneForAMap) {
  config::GridScenario s = tiny_scenario();
  s.worlds = 5;  // not random: the count is not used
  auto j = nlohmann::json::parse(gridworld_summary_json(s, {tiny_satisficing()}));
  EXPECT_EQ(j["worlds"], 1);
  EXPECT_EQ(j["algorithms"][0]["worlds"], 1);
  s.random_world = true;
  j = nlohmann::json::parse(gridworld_summary_json(s, {tiny_satisficing()}));
  EXPECT_EQ(j["worlds"], 5);
  EXPECT_EQ(j["algorithms"][0]["worlds"], 5);
}

TEST(GridworldSummaryJson, NoResultsIsAnEmptyList) {
  const auto j = nlohmann::json::parse(gridworld_summary_json(tiny_scenario(), {}));
  ASSERT_TRUE(j["algorithms"].is_array());
  EXPECT_TRUE(j["algorithms"].empty());
}

// Tables of the algorithm's kind, told apart by the value of G (or Q) in state 0, action 0.
learner::Tables marked_tables(learner::Algorithm a, double mark) {
  learner::Tables t(3, 4, learner::table_kind(a), 0.0);
  if (t.kind() == learner::TableKind::GainLoss) t.g(0, 0) = mark;
  else t.q(0, 0) = mark;
  return t;
}

TEST(GridworldOutputsSet, OneLearnersTablesAreNamedAfterTheAlgorithmAlone) {
  const config::GridScenario s = tiny_scenario();
  AlgorithmResult a = tiny_satisficing(), b;
  a.curve.push_back({100, 20.5, 1, 2, 0.5, 0.1, 0.2, 1, 1.5});
  a.tables.push_back(marked_tables(a.algorithm, 7));
  b.algorithm = learner::Algorithm::Greedy;  // kept no tables: no file
  const OutputSet out = gridworld_outputs(s, {a, b});
  std::vector<std::string> names;
  for (const auto& [name, bytes] : out.files()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"curve.csv", "report.md", "scenario.toml", "summary.json",
                                             "tables/satisficing.tables", "worlds.csv"}));
  EXPECT_EQ(out.files().at("curve.csv"), curve_csv({a, b}));
  EXPECT_EQ(out.files().at("worlds.csv"), worlds_csv({a, b}));
  EXPECT_EQ(out.files().at("summary.json"), gridworld_summary_json(s, {a, b}));

  // Learner 0 of world 0, trained for the scenario's epochs with its parameters.
  const learner::TableFile f = learner::parse_tables(out.files().at("tables/satisficing.tables"), "t");
  EXPECT_EQ(f.header.algorithm, learner::Algorithm::Satisficing);
  EXPECT_EQ(f.header.seed, learner_seed(3, 0, 0));
  EXPECT_EQ(f.header.epochs_trained, 200u);
  EXPECT_EQ(f.header.params.gamma, 0.9);
  EXPECT_EQ(f.tables, a.tables[0]);
}

TEST(GridworldOutputsSet, EveryLearnersTablesAreNamedAndSeededByWorldAndLearner) {
  // Two worlds of two learners: table i is world i / 2, learner i % 2.
  config::GridScenario s = tiny_scenario();
  s.random_world = true;
  s.worlds = 2;
  AlgorithmResult r;
  r.algorithm = learner::Algorithm::Greedy;
  for (int i = 0; i < 4; ++i) r.tables.push_back(marked_tables(r.algorithm, 10 + i));
  const OutputSet out = gridworld_outputs(s, {r});
  const std::pair<const char*, int> expected[] = {{"tables/greedy_w0_l0.tables", 0},
                                                  {"tables/greedy_w0_l1.tables", 1},
                                                  {"tables/greedy_w1_l0.tables", 2},
                                                  {"tables/greedy_w1_l1.tables", 3}};
  for (const auto& [name, i] : expected) {
    ASSERT_TRUE(out.contains(name)) << name;
    const learner::TableFile f = learner::parse_tables(out.files().at(name), name);
    EXPECT_EQ(f.header.seed, learner_seed(3, i / 2, i % 2)) << name;
    EXPECT_EQ(f.tables.q(0, 0), 10.0 + i) << name;
  }
  EXPECT_FALSE(out.contains("tables/greedy.tables"));
}

TEST(GridworldOutputsSet, TheEffectiveScenarioSaysWhatItIsAndLoadsBackToTheSameScenario) {
  const config::GridScenario s = tiny_scenario({{"seed", "11"}, {"experiment.test_every", "50"}});
  const std::string toml = gridworld_outputs(s, {}).files().at("scenario.toml");
  const std::string comment =
      "# Effective scenario: defaults and overrides applied. `satsim run` on this file repeats the run.\n";
  ASSERT_EQ(toml.rfind(comment, 0), 0u) << toml;
  const auto again = std::get<config::GridScenario>(config::load_scenario_text(toml, "scenario.toml", kScenarios).spec);
  EXPECT_EQ(again.seed, 11u);
  EXPECT_EQ(again.experiment.test_every, 50);
  EXPECT_EQ(again.map_text, "S.G\n");
  EXPECT_EQ(config::grid_scenario_to_toml(again), config::grid_scenario_to_toml(s));
}

}  // namespace
}  // namespace satsim::runner
