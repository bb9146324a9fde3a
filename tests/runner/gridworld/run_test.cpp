// `satsim run` of a gridworld scenario (runner/gridworld/run.h), in process on a three-cell map:
// the folder it leaves, the lines it prints (by hand, from a checkpoint of finished learners
// whose traces are made up here), a checkpoint of another scenario refused, and what a
// checkpoint is said to hold.

#include "runner/gridworld/run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/output/run_folder.h"
#include "tests/runner/gridworld/tiny_scenario.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_gridworld_run");

// The shared tiny scenario (tests/runner/gridworld/tiny_scenario.h) with two test points
// (epochs 100 and 200); the steady state is the last point alone and a curve converges at the
// first point within 20 % of it. No tables either: finished learners need none in a checkpoint.
config::GridScenario tiny(std::vector<config::Override> overrides = {}) {
  overrides.insert(overrides.begin(), {{"experiment.steady_points", "1"},
                                       {"experiment.running_mean_points", "1"},
                                       {"experiment.convergence_tolerance", "0.2"},
                                       {"output.tables", "\"none\""}});
  return test::tiny_scenario(overrides);
}

// A run into `out` that resumes from `file`.
RunRequest resuming(const fs::path& out, const CheckpointFile& file) {
  RunRequest request;
  request.out_dir = out;
  request.resume = &file;
  return request;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

TEST(GridworldRun, WritesEveryOutputAndItsOriginAndReportsProgressToTheEnd) {
  const fs::path out = kRoot.fresh_for_test();
  RunRequest request;
  request.out_dir = out;
  request.origin = "/scenarios/tiny.toml";
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  std::optional<double> last_eta_s;
  request.progress = [&](const RunProgress& p) {
    calls.emplace_back(p.done, p.total);
    last_eta_s = p.eta_s;
  };
  const std::string text = run_gridworld_scenario(tiny(), request);
  // A finished run leaves no checkpoint behind, and records where it came from.
  EXPECT_EQ(entries(out), (std::set<std::string>{".satsim-run", "curve.csv", "report.md", "scenario.toml",
                                                 "summary.json", "worlds.csv"}));
  EXPECT_EQ(read_file(out / kOriginFile), "/scenarios/tiny.toml\n");
  // Two algorithms of two learners: the last call says all four are done.
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), (std::pair<std::size_t, std::size_t>{4, 4}));
  for (const auto& [done, total] : calls) EXPECT_EQ(total, 4u);
  // The run's ETA (runner/gridworld/learner_eta.h) comes with it: nothing left at the end.
  ASSERT_TRUE(last_eta_s.has_value());
  EXPECT_EQ(*last_eta_s, 0.0);
  // A line an algorithm, in the scenario's order, with the numbers of summary.json.
  const auto j = nlohmann::json::parse(read_file(out / "summary.json"));
  const std::regex line(R"((\S+) +steady path ([0-9.]+)  collisions ([0-9.]+)  .*\(reached [0-9.]+\)  \([0-9.]+ s\)\n)");
  std::smatch m;
  std::string rest = text;
  for (const char* name : {"satisficing", "greedy"}) {
    ASSERT_TRUE(std::regex_search(rest, m, line)) << text;
    EXPECT_EQ(m.position(0), 0) << text;
    EXPECT_EQ(m[1], name);
    EXPECT_EQ(m[0].str().find(" steady"), 18u) << "names are padded to 18";
    const auto& a = j["algorithms"][name == std::string("satisficing") ? 0 : 1];
    char path[32], coll[32];
    std::snprintf(path, sizeof path, "%.1f", a["steady_path_length"].get<double>());
    std::snprintf(coll, sizeof coll, "%.3f", a["steady_collisions"].get<double>());
    EXPECT_EQ(m[2], path);
    EXPECT_EQ(m[3], coll);
    rest = m.suffix();
  }
  EXPECT_EQ(rest, "");
}

// A finished learner of the tiny scenario: two test points.
LearnerSlot finished(std::vector<double> path, std::vector<double> collisions, std::vector<double> reached) {
  LearnerSlot slot;
  slot.status = LearnerSlot::Status::Finished;
  slot.progress.epochs_done = 200;
  slot.progress.trace = {std::move(path), std::move(collisions), std::move(reached), {1, 1}, 500, 0};
  return slot;
}

// Every learner finished: resuming trains nothing and reduces these traces.
GridCheckpoint all_finished() {
  GridCheckpoint c;
  c.algorithms.resize(2);
  c.algorithms[0].wall_seconds = 2.5;
  c.algorithms[0].learners = {finished({10, 6}, {1, 0}, {1, 1}), finished({14, 6}, {0, 0}, {0, 1})};
  c.algorithms[1].learners = {finished({20, 20}, {2, 2}, {0, 0}), finished({20, 20}, {2, 2}, {0, 0})};
  return c;
}

TEST(GridworldRun, ResumedFromFinishedLearnersPrintsTheirSteadyStatesByHand) {
  const fs::path out = kRoot.fresh_for_test();
  const CheckpointFile file{"gridworld", 0, "", encode_grid_checkpoint(all_finished())};
  const RunRequest request = resuming(out, file);
  const std::string text = run_gridworld_scenario(tiny(), request);
  // Satisficing: the curve is 12 then 6 steps, 0.5 then 0 collisions; the steady state is the
  // last point, which the first is not within 20 % of: it converged at epoch 200, every trial
  // reaching the goal. Greedy: flat at 20 steps and 2 collisions, never reaching the goal.
  const std::regex expected(
      "satisficing        steady path 6\\.0  collisions 0\\.000  converged at epoch 200 to goal \\(reached 1\\.00\\)  "
      "\\(([0-9.]+) s\\)\n"
      "greedy             steady path 20\\.0  collisions 2\\.000  converged at epoch 100 to no goal \\(reached "
      "0\\.00\\)  \\([0-9.]+ s\\)\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(text, m, expected)) << text;
  EXPECT_GE(std::stod(m[1]), 2.5) << "the wall time spent before the stop counts";
  const auto j = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(j["algorithms"][0]["env_steps"], 1000);  // 500 a learner
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
}

TEST(GridworldRun, ACheckpointOfAnotherScenarioIsRefusedAndNothingIsWritten) {
  const fs::path out = kRoot.fresh_for_test();
  const CheckpointFile file{"gridworld", 0, "", encode_grid_checkpoint(all_finished())};
  const RunRequest request = resuming(out, file);
  // Three learners a world where the checkpoint has two.
  EXPECT_EQ(test::input_error_of([&] { run_gridworld_scenario(tiny({{"experiment.learners", "3"}}), request); }),
            (out / "checkpoint/state.ckpt").string() +
                ": checkpoint: has another number of learners than the scenario (rerun without --resume to start "
                "again)");
  EXPECT_FALSE(fs::exists(out));
}

TEST(GridworldRun, ACheckpointIsDescribedByItsLearnersOverEveryAlgorithm) {
  GridCheckpoint c;
  c.algorithms.resize(1);  // greedy not started yet
  LearnerSlot mid;
  mid.status = LearnerSlot::Status::InProgress;
  mid.progress.epochs_done = 100;
  mid.progress.trace = {{8}, {0}, {1}, {2}, 40, 0};
  mid.progress.tables = learner::Tables(3, 4, learner::TableKind::GainLoss, 0.0);  // the map's 3 cells
  c.algorithms[0].learners = {finished({10, 6}, {1, 0}, {1, 1}), mid};
  const CheckpointFile file{"gridworld", 0, "", encode_grid_checkpoint(c)};
  EXPECT_EQ(describe_gridworld_checkpoint(tiny(), file, "state.ckpt"),
            "1 of 4 learners finished, 1 saved mid-way; no output written yet");
  EXPECT_EQ(describe_gridworld_checkpoint(tiny({{"learner.algorithms", R"(["satisficing"])"}}), file, "state.ckpt"),
            "1 of 2 learners finished, 1 saved mid-way; no output written yet");
  const CheckpointFile empty{"gridworld", 0, "", ""};
  EXPECT_EQ(test::input_error_of([&] { describe_gridworld_checkpoint(tiny(), empty, "dir/state.ckpt"); }),
            "dir/state.ckpt: checkpoint: truncated or corrupt (rerun without --resume to start again)");
}

}  // namespace
}  // namespace satsim::runner
