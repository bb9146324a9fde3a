// `satsim run` of a car-following scenario (runner/following/run.h), in process: the folder it
// leaves and the lines it prints for a trained run and for a policy that never pushes, and what
// a checkpoint file is said to hold.

#include "runner/following/run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <regex>
#include <string>

#include "core/atomic_file.h"
#include "runner/following/checkpoint.h"
#include "runner/output/run_folder.h"
#include "tests/runner/following/short_scenario.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_following_run");

std::string run(const config::FollowingScenario& s, const fs::path& out) {
  RunRequest request;
  request.out_dir = out;
  request.origin = "/scenarios/short.toml";
  return run_following_scenario(s, request);
}

TEST(FollowingRunScenario, TrainingOnlyPrintsTheTrainingLineFromTheSummarysNumbers) {
  const fs::path out = kRoot.fresh_for_test();
  const auto s = test::short_scenario({{"phases.run", "\"train\""}, {"output.figures", "false"}});
  const std::string text = run(s, out);
  EXPECT_EQ(read_file(out / kOriginFile), "/scenarios/short.toml\n");
  EXPECT_FALSE(fs::exists(out / "checkpoint"));  // the finished run replaced it
  const auto j = nlohmann::json::parse(read_file(out / "summary.json"));
  char expected[256];
  std::snprintf(expected, sizeof expected,
                "trained 120 s on driver 0: %llu decisions, %llu collisions, policy applies force in %llu of 81 "
                "states\n",
                j["train_decisions"].get<unsigned long long>(), j["train_collisions"].get<unsigned long long>(),
                j["policy_force_states"].get<unsigned long long>());
  // No subjects: no danger line; then the wall time.
  const std::regex wall("wall [0-9]+\\.[0-9] s\n");
  ASSERT_EQ(text.rfind(expected, 0), 0u) << text;
  EXPECT_TRUE(std::regex_match(text.substr(std::string(expected).size()), wall)) << text;
}

TEST(FollowingRunScenario, APolicyThatNeverPushesChangesNoSubjectsDanger) {
  // Both segments of a subject meet the same lead and noise (common seeds), and a pedal that
  // never pushes is the passive one: the same danger in both, no reduction, nobody better,
  // every paired difference zero (Wilcoxon p = 1).
  const fs::path out = kRoot.fresh_for_test();
  const auto s = test::short_scenario({{"phases.run", "\"test\""},
                                       {"phases.policy", "\"" + (test::kScenarios / "following/policies/never.tables").string() + "\""},
                                       {"phases.test.subjects", "2"},
                                       {"simulation.test_duration_s", "20"},
                                       {"output.figures", "false"}});
  const std::string text = run(s, out);
  const std::regex expected(
      "imminent danger \\(headway < 0\\.7 s\\): haptic ([0-9.]+), passive ([0-9.]+), reduction 0\\.0 % "
      "\\(Wilcoxon p = 1\\), 0 of 2 subjects better\n"
      "wall [0-9]+\\.[0-9] s\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(text, m, expected)) << text;
  EXPECT_EQ(m[1], m[2]);
  EXPECT_FALSE(fs::exists(out / "logs/train.csv"));
  EXPECT_TRUE(fs::exists(out / "logs/subject_02_passive.csv"));
}

TEST(FollowingRunScenario, ACheckpointFileIsDecodedAgainstTheScenarioAndDescribed) {
  const auto s = test::short_scenario();
  FollowingCheckpoint c;
  c.subjects.resize(3);  // the short scenario's subjects, none finished
  const CheckpointFile file{"car_following", 0, "", encode_following_checkpoint(c)};
  EXPECT_EQ(describe_following_checkpoint_file(s, file, "state.ckpt", "/nonexistent"),
            "training not finished (it runs again), 0 of 3 subjects finished");
  const CheckpointFile empty{"car_following", 0, "", ""};
  EXPECT_EQ(test::input_error_of([&] { describe_following_checkpoint_file(s, empty, "dir/state.ckpt", "/nonexistent"); }),
            "dir/state.ckpt: checkpoint: truncated or corrupt (rerun without --resume to start again)");
}

}  // namespace
}  // namespace satsim::runner
