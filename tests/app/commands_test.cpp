// app/commands.h without running a subcommand: the exit codes, the threads a request
// resolves to, the out-of-memory line, and the option defaults that docs/SWEEPS.md and
// --help state.
#include "app/commands.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "app/progress_line.h"

namespace satsim::app {
namespace {

// README.md, "Exit codes": scripts tell bad input from a failed run by them.
TEST(Commands, ExitCodesAreTheDocumentedOnes) {
  EXPECT_EQ(kExitOk, 0);
  EXPECT_EQ(kExitFailure, 1);
  EXPECT_EQ(kExitBadInput, 2);
}

TEST(Commands, ThreadsAreThoseRequestedOrEveryCore) {
  EXPECT_EQ(resolve_threads(1), 1);
  EXPECT_EQ(resolve_threads(64), 64);  // more than the cores is the user's choice, not capped
  const unsigned cores = std::thread::hardware_concurrency();
  EXPECT_EQ(resolve_threads(0), cores == 0 ? 1 : static_cast<int>(cores));  // an unknown count: one, not zero
  EXPECT_EQ(resolve_threads(RunOptions{}.threads), resolve_threads(0));     // the default, 0, is every core
}

// Running out of memory is a failure of the run (1), not bad input, and its line stays one
// line whatever the context holds.
TEST(Commands, OutOfMemoryIsOneLineAndAFailedRun) {
  testing::internal::CaptureStderr();
  const int code = out_of_memory("satsim run: odd\nname.toml");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "satsim run: odd name.toml: out of memory (std::bad_alloc)\n");
  EXPECT_EQ(code, kExitFailure);
}

TEST(Commands, SweepAndBenchPaperEmitTheDocumentedClusterDefaults) {
  // docs/SWEEPS.md: --time 04:00:00 and --cpus 2 per array task, one shard per run.
  const SweepOptions sweep;
  const BenchPaperOptions paper;
  EXPECT_EQ(sweep.time, "04:00:00");
  EXPECT_EQ(sweep.cpus, 2);
  EXPECT_EQ(sweep.shards, 0u);
  EXPECT_EQ(paper.time, sweep.time);
  EXPECT_EQ(paper.cpus, sweep.cpus);
  EXPECT_EQ(paper.shards, sweep.shards);
}

TEST(Commands, ProgressDefaultsToAutoAndNotQuiet) {
  for (const std::string& progress : {RunOptions{}.progress, SweepOptions{}.progress, BenchPaperOptions{}.progress})
    EXPECT_EQ(progress_mode(progress, false), ProgressMode::Auto) << progress;
  EXPECT_FALSE(RunOptions{}.quiet);
  EXPECT_FALSE(SweepOptions{}.quiet);
  EXPECT_FALSE(BenchPaperOptions{}.quiet);
}

}  // namespace
}  // namespace satsim::app
