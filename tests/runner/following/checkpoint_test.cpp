#include "runner/following/checkpoint.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/stop_request.h"
#include "runner/checkpoint/file.h"
#include "runner/following/outputs.h"
#include "tests/runner/following/short_scenario.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

config::FollowingScenario load() { return test::short_scenario(); }

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("satsim_following_checkpoint", name); }

FollowingCheckpoint read_back(const std::filesystem::path& dir, const config::FollowingScenario& s) {
  const CheckpointFile f = read_checkpoint_for(dir, "car_following", scenario_hash(config::ScenarioSpec(s)));
  return decode_following_checkpoint(f.payload, "state.ckpt", s, dir);
}

void expect_same_outputs(const OutputSet& a, const OutputSet& b) {
  ASSERT_EQ(a.files().size(), b.files().size());
  for (const auto& [name, bytes] : a.files()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(b.contains(name));
    if (name != "summary.json") {
      EXPECT_TRUE(bytes == b.files().at(name));
      continue;
    }
    auto ja = nlohmann::json::parse(bytes), jb = nlohmann::json::parse(b.files().at(name));
    for (const char* k : kTimingKeys) {
      ja.erase(k);
      jb.erase(k);
    }
    EXPECT_EQ(ja, jb);
  }
}

// The suite's scenario and run, made once, on first use.
class FollowingCheckpointTest : public test::ScenarioSuite<[] { return load(); }> {
 protected:
  static const OutputSet& reference() {
    static const OutputSet kept = [] {
      FollowingOptions o;
      o.threads = 2;
      return following_outputs(scenario(), run_following(scenario(), o));
    }();
    return kept;
  }
};

TEST_F(FollowingCheckpointTest, BoundaryCheckpointsHoldTrainingAndSubjectsWithTheirLogs) {
  const auto dir = fresh_dir("boundaries");
  FollowingOptions o;
  o.threads = 2;
  o.checkpoint_out = dir;
  o.checkpoint_every_s = 1e-9;  // at every boundary
  const FollowingResult r = run_following(scenario(), o);
  expect_same_outputs(reference(), following_outputs(scenario(), r));  // checkpoints change nothing

  const FollowingCheckpoint c = read_back(dir, scenario());
  ASSERT_TRUE(c.training.has_value());
  EXPECT_TRUE(c.training->tables == r.training->tables);
  EXPECT_EQ(c.training->decisions, r.training->decisions);
  EXPECT_EQ(c.training->visits, r.training->visits);
  EXPECT_EQ(c.training->rewarded_decisions, r.training->rewarded_decisions);
  EXPECT_EQ(c.training->metrics.danger_steps, r.training->metrics.danger_steps);
  EXPECT_EQ(c.training->metrics.min_gap_m, r.training->metrics.min_gap_m);
  EXPECT_TRUE(c.training->log_csv == r.training->log_csv);  // read back from logs/train.csv
  ASSERT_EQ(c.subjects.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(c.subjects[i].has_value()) << i;
    EXPECT_EQ(c.subjects[i]->profile.index, static_cast<int>(i) + 1);
    EXPECT_EQ(c.subjects[i]->haptic_first, r.subjects[i].haptic_first);
    EXPECT_EQ(c.subjects[i]->haptic.danger_fraction, r.subjects[i].haptic.danger_fraction);
    EXPECT_EQ(c.subjects[i]->passive.workload_effort_N, r.subjects[i].passive.workload_effort_N);
    EXPECT_TRUE(c.subjects[i]->passive_log == r.subjects[i].passive_log);
  }
  EXPECT_EQ(describe_following_checkpoint(c, scenario()),
            "training saved, 3 of 3 subjects finished (their logs written)");

  // A log changed after the checkpoint is refused, not continued from.
  write_file_atomic(dir / "checkpoint/logs/subject_02_haptic.csv", "time_s\n");
  try {
    read_back(dir, scenario());
    ADD_FAILURE() << "a changed log was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "state.ckpt: checkpoint: names " + (dir / "checkpoint/logs/subject_02_haptic.csv").string() +
                  ", which changed since the checkpoint (rerun without --resume to start again)");
  }
}

TEST_F(FollowingCheckpointTest, SomeSubjectsFinishedResumesToTheSameBytesOnAnotherThreadCount) {
  const auto dir = fresh_dir("partial");
  FollowingOptions o;
  o.threads = 2;
  o.checkpoint_out = dir;
  o.checkpoint_every_s = 1e-9;
  run_following(scenario(), o);
  // As if stopped with only subject 2 finished (subjects finish in any order on threads).
  FollowingCheckpoint saved = read_back(dir, scenario());
  saved.subjects[0].reset();
  saved.subjects[2].reset();
  EXPECT_EQ(describe_following_checkpoint(saved, scenario()),
            "training saved, 1 of 3 subjects finished (their logs written)");
  FollowingOptions again;
  again.threads = 1;
  again.resume = &saved;
  expect_same_outputs(reference(), following_outputs(scenario(), run_following(scenario(), again)));
}

TEST_F(FollowingCheckpointTest, AStopDuringTrainingKeepsNothingToContinueButSaysSo) {
  const auto dir = fresh_dir("training");
  request_stop(SIGTERM);  // before the first decision
  FollowingOptions o;
  o.checkpoint_out = dir;
  EXPECT_THROW(run_following(scenario(), o), StopRequested);
  clear_stop_request();
  const FollowingCheckpoint saved = read_back(dir, scenario());
  EXPECT_FALSE(saved.training.has_value());
  EXPECT_EQ(describe_following_checkpoint(saved, scenario()),
            "training not finished (it runs again), 0 of 3 subjects finished");
  FollowingOptions again;
  again.resume = &saved;
  expect_same_outputs(reference(), following_outputs(scenario(), run_following(scenario(), again)));
}


std::string following_decode_error(const std::string& payload) {
  try {
    (void)decode_following_checkpoint(payload, "state.ckpt", load(), "/nonexistent");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(decoded)";
}

// Training tables of another size than the scenario's 81 states x 3 actions were read past
// their end ("haptic action 1693450036"): they are refused before any value is read.
TEST(FollowingCheckpointDecode, RefusesTablesOfAnotherSizeThanTheScenarios) {
  for (std::uint64_t states : {1u, 10u, 82u}) {
    ByteWriter w;
    w.u8(1);  // training finished
    w.u64(states);
    w.u64(3);
    const std::vector<double> values(states * 3, 0.5);
    w.f64s(values);
    w.f64s(values);
    EXPECT_EQ(following_decode_error(w.bytes()),
              "state.ckpt: checkpoint: has tables of " + std::to_string(states) +
                  " states and 3 actions; the scenario's learner has 81 and 3 (rerun without --resume to start "
                  "again)");
  }
  ByteWriter w;
  w.u8(1);
  w.u64(81);
  w.u64(2);
  EXPECT_EQ(following_decode_error(w.bytes()),
            "state.ckpt: checkpoint: has tables of 81 states and 2 actions; the scenario's learner has 81 and 3 "
            "(rerun without --resume to start again)");
}

}  // namespace
}  // namespace satsim::runner

