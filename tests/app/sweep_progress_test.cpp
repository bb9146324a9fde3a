// app/sweep_progress.h: a sweep's progress line on stderr, off unless asked for off a
// terminal, its end a 100 % line of learners (gridworld) or runs (car-following); and this
// executable's path for cluster scripts.
#include "app/sweep_progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace satsim::app {
namespace {

// What one report to a fresh line writes on stderr (captured: a file, not a terminal). The
// first report starts the clock, so its line says 0 s elapsed and a rate of 0.
std::string first_report(ProgressMode mode, const runner::SweepProgress& p) {
  testing::internal::CaptureStderr();
  if (const auto line = sweep_progress_line(mode)) line(p);
  return testing::internal::GetCapturedStderr();
}

runner::SweepProgress progress(std::size_t done, std::size_t pending, std::size_t learners_done,
                               std::size_t learners_total) {
  return {.done = done, .pending = pending, .learners_done = learners_done, .learners_total = learners_total};
}

TEST(SweepProgress, NothingWhenNeverNorOnAutoOffATerminal) {
  EXPECT_FALSE(sweep_progress_line(ProgressMode::Never));
  testing::internal::CaptureStderr();
  const bool on = static_cast<bool>(sweep_progress_line(ProgressMode::Auto));
  testing::internal::GetCapturedStderr();
  EXPECT_FALSE(on);
}

TEST(SweepProgress, AGridworldSweepEndsOnAllItsLearners) {
  // 37 of 40 learners counted when the last run ends: the end is still the one 100 % line.
  EXPECT_EQ(first_report(ProgressMode::Always, progress(3, 3, 37, 40)),
            "  40/40 learners (3/3 runs)  100.0%  0 learners/min  elapsed 0s  eta 0s\n");
  // Before the end a log waits kLogIntervalS for its first line.
  EXPECT_EQ(first_report(ProgressMode::Always, progress(1, 3, 10, 40)), "");
}

TEST(SweepProgress, AllLearnersCountedBeforeTheLastRunIsWrittenIsNotTheEnd) {
  // Every learner finished, one run still writing its outputs: no 100 % line yet (a log
  // waits), and the end, when it comes, says every run.
  testing::internal::CaptureStderr();
  if (const auto line = sweep_progress_line(ProgressMode::Always)) {
    line(progress(2, 3, 40, 40));
    line(progress(3, 3, 40, 40));
  }
  const std::string out = testing::internal::GetCapturedStderr();
  // One line; its rate depends on the clock between the two reports, so only its start is fixed.
  EXPECT_EQ(out.rfind("  40/40 learners (3/3 runs)  100.0%  ", 0), 0u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

TEST(SweepProgress, ACarFollowingSweepCountsRuns) {
  EXPECT_EQ(first_report(ProgressMode::Always, progress(2, 2, 0, 0)),
            "  2/2 runs  100.0%  0 runs/min  elapsed 0s  eta 0s\n");
}

TEST(SelfExecutable, IsThisExecutablesAbsolutePath) {
  const std::filesystem::path self = self_executable();
  EXPECT_TRUE(self.is_absolute()) << self;
  EXPECT_EQ(self.filename(), "app_test");
  EXPECT_TRUE(std::filesystem::equivalent(self, "/proc/self/exe"));
}

}  // namespace
}  // namespace satsim::app
