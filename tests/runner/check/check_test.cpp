// runner/check/check.h: metric paths into summary.json, hashes, and the in-place rewrite
// of expected hashes.
#include "runner/check/check.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {
namespace {

const char* kSummary = R"({
  "mode": "gridworld", "worlds": 10, "collisions_haptic": 0,
  "algorithms": [
    {"algorithm": "satisficing", "steady_collisions": 0.5, "convergence_epoch": null},
    {"algorithm": "greedy", "steady_collisions": 3.25, "convergence_epoch": 1200}
  ]
})";

config::MetricBand band(const std::string& metric, std::optional<double> min, std::optional<double> max) {
  config::MetricBand b;
  b.metric = metric;
  b.min = min;
  b.max = max;
  return b;
}

TEST(Check, MetricPathsSelectArrayElementsByAlgorithmOrIndex) {
  const auto rows = evaluate_bands({band("algorithms.satisficing.steady_collisions", 0.0, 2.0),
                                    band("algorithms.greedy.steady_collisions", 0.0, 2.0),
                                    band("algorithms.1.convergence_epoch", 1200.0, 1200.0),
                                    band("collisions_haptic", std::nullopt, 0.0)},
                                   kSummary);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].status, CheckStatus::Pass);
  EXPECT_EQ(rows[0].measured, "0.5");
  EXPECT_EQ(rows[1].status, CheckStatus::Fail);
  EXPECT_EQ(rows[1].measured, "3.25");
  EXPECT_EQ(rows[1].expected, "[0, 2]");
  EXPECT_EQ(rows[2].status, CheckStatus::Pass);
  EXPECT_EQ(rows[3].status, CheckStatus::Pass);
}

TEST(Check, NullFailsAndAMissingMetricIsBadInput) {
  const auto rows = evaluate_bands({band("algorithms.satisficing.convergence_epoch", 0.0, std::nullopt),
                                    band("algorithms.softmax.steady_collisions", 0.0, 1.0),
                                    band("algorithms.satisficing.nope", 0.0, 1.0)},
                                   kSummary);
  EXPECT_EQ(rows[0].status, CheckStatus::Fail);
  EXPECT_EQ(rows[0].note, "not a number");
  EXPECT_EQ(rows[1].status, CheckStatus::BadInput);
  EXPECT_EQ(rows[1].note, "summary.json has no metric 'algorithms.softmax.steady_collisions'");
  EXPECT_EQ(rows[2].status, CheckStatus::BadInput);
}

TEST(Check, HashRowsSayHowToUpdate) {
  const std::string bytes = "a,b\n1,2\n";
  const std::string good = hex64(fnv1a64(bytes));
  EXPECT_EQ(evaluate_hash("curve.csv", good, bytes).status, CheckStatus::Pass);
  const CheckRow bad = evaluate_hash("curve.csv", "0000000000000000", bytes);
  EXPECT_EQ(bad.status, CheckStatus::Fail);
  EXPECT_EQ(bad.measured, good);
  EXPECT_EQ(bad.note, "hash differs: run satsim check --update if the change is intended");
  EXPECT_EQ(evaluate_hash("curve.csv", good, std::nullopt).status, CheckStatus::BadInput);
}

TEST(Check, RewriteHashesKeepsEverythingElse) {
  const std::string text =
      "# top comment\n"
      "mode = \"gridworld\"\n"
      "[expectations]\n"
      "x = { max = 1 }  # band\n"
      "[expectations.hashes]\n"
      "# why these files\n"
      "\"curve.csv\" = \"0000000000000000\"   # curve\n"
      "worlds.csv = '1111111111111111'\n"
      "\"tables/a.tables\" = \"2222222222222222\"\n";
  const std::string out = rewrite_hashes(
      text, "s.toml", {{"curve.csv", "aaaaaaaaaaaaaaaa"}, {"worlds.csv", "bbbbbbbbbbbbbbbb"}});
  EXPECT_EQ(out,
            "# top comment\n"
            "mode = \"gridworld\"\n"
            "[expectations]\n"
            "x = { max = 1 }  # band\n"
            "[expectations.hashes]\n"
            "# why these files\n"
            "\"curve.csv\" = \"aaaaaaaaaaaaaaaa\"   # curve\n"
            "worlds.csv = 'bbbbbbbbbbbbbbbb'\n"
            "\"tables/a.tables\" = \"2222222222222222\"\n");
  EXPECT_THROW((void)rewrite_hashes(text, "s.toml", {{"other.csv", "aaaaaaaaaaaaaaaa"}}), InputError);
}

TEST(Check, ExitCodesAndJunit) {
  ScenarioCheck pass;
  pass.file = "a.toml";
  pass.rows.push_back({"m", "[0, 1]", "0.5", CheckStatus::Pass, ""});
  ScenarioCheck fail = pass;
  fail.file = "b<c>.toml";
  fail.rows.push_back({"n", "<= 1", "2", CheckStatus::Fail, "outside the band"});
  ScenarioCheck bad;
  bad.file = "c.toml";
  bad.error = "c.toml:1:1: mode: is required";
  EXPECT_EQ(check_exit_code({pass}), 0);
  EXPECT_EQ(check_exit_code({pass, fail}), 1);
  EXPECT_EQ(check_exit_code({fail, bad}), 2);
  const std::string xml = check_junit_xml({pass, fail, bad});
  EXPECT_NE(xml.find("<testsuites name=\"satsim check\" tests=\"4\" failures=\"1\" errors=\"1\">"), std::string::npos);
  EXPECT_NE(xml.find("<testsuite name=\"b&lt;c&gt;.toml\" tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"expected &lt;= 1, measured 2: outside the band\"/>"), std::string::npos);
  const std::string table = format_check_table({pass, fail});
  EXPECT_NE(table.find("b<c>.toml  n       <= 1      2         FAIL  outside the band"), std::string::npos) << table;
  EXPECT_NE(table.find("1 of 2 scenarios passed"), std::string::npos);
}

// A tiny scenario in a temporary folder: the Figure 1 map, 2 learners, 20 epochs.
std::filesystem::path write_scenario(const std::string& name, const std::string& expectations) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "check_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  write_file_atomic(file, "mode = \"gridworld\"\nname = \"tiny\"\nseed = 3\n[world]\nmap = \"" SATSIM_SOURCE_DIR
                          "/scenarios/maps/figure1.txt\"\n[experiment]\nlearners = 2\nepochs = 20\ntest_every = 10\n"
                          "[output]\ntables = \"none\"\n" +
                              expectations);
  return file;
}

TEST(Check, AFileWithoutExpectationsIsBadInput) {
  const ScenarioCheck c = check_scenario(write_scenario("none.toml", ""), {});
  EXPECT_NE(c.error.find("expectations: nothing to check (no [expectations] table)"), std::string::npos) << c.error;
  EXPECT_EQ(check_exit_code({c}), 2);
}

TEST(Check, UpdateRewritesAWrongHashAndThenPasses) {
  const auto file = write_scenario("update.toml",
                                   "[expectations]\nepochs = { equals = 20 }\n[expectations.hashes]\n"
                                   "\"curve.csv\" = \"0000000000000000\"  # keep me\n");
  const ScenarioCheck before = check_scenario(file, {});
  ASSERT_EQ(before.rows.size(), 2u) << before.error;
  EXPECT_EQ(before.rows[0].status, CheckStatus::Pass);
  EXPECT_EQ(before.rows[1].status, CheckStatus::Fail);
  EXPECT_EQ(check_exit_code({before}), 1);
  CheckOptions update;
  update.update = true;
  const ScenarioCheck updated = check_scenario(file, update);
  EXPECT_TRUE(updated.rewritten);
  EXPECT_EQ(updated.rows[1].status, CheckStatus::Updated);
  const std::string text = read_file(file);
  EXPECT_NE(text.find("\"curve.csv\" = \"" + before.rows[1].measured + "\"  # keep me\n"), std::string::npos) << text;
  const ScenarioCheck after = check_scenario(file, {});
  EXPECT_TRUE(after.passed());
  EXPECT_EQ(after.rows[1].measured, before.rows[1].measured);  // the run is deterministic
}

}  // namespace
}  // namespace satsim::runner
