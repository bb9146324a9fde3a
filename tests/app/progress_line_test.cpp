#include "app/progress_line.h"

#include <gtest/gtest.h>

namespace satsim::app {
namespace {

// A ProgressLine on a fake clock, writing into `text`.
struct Harness {
  double now = 0;
  std::string text;
  ProgressLine line;
  Harness(ProgressMode mode, bool terminal)
      : line(mode, terminal, [this] { return now; }, [this](const std::string& t) { text += t; }) {}
};

TEST(ProgressLine, OnALogAtMostOneLinePerIntervalAndTheLastOnce) {
  Harness h(ProgressMode::Always, false);
  for (int t = 0; t <= 25; ++t) {
    h.now = t;
    h.line.show(static_cast<std::size_t>(t), 30, "learners");
  }
  // t = 0 starts the clock; lines at 10 s and 20 s only, 1 learner per second.
  EXPECT_EQ(h.text,
            "  10/30 learners   33.3%  60 learners/min  elapsed 10s  eta 20s\n"
            "  20/30 learners   66.7%  60 learners/min  elapsed 20s  eta 10s\n");
  h.now = 27;
  h.line.show(30, 30, "learners");
  h.now = 28;
  h.line.show(30, 30, "learners");  // a sweep reports its end twice: one 100 % line
  EXPECT_EQ(h.text.substr(h.text.rfind("  30/30")), "  30/30 learners  100.0%  66.7 learners/min  elapsed 27s  eta 0s\n");
}

TEST(ProgressLine, AutoIsSilentOffATerminalAndNeverIsSilent) {
  Harness log(ProgressMode::Auto, false), never(ProgressMode::Never, true);
  for (auto* h : {&log, &never}) {
    h->now = 20;
    h->line.show(1, 2, "runs");
    h->line.show(2, 2, "runs");
    EXPECT_EQ(h->text, "");
  }
  EXPECT_EQ(progress_mode("always", true), ProgressMode::Never) << "--quiet wins";
  EXPECT_EQ(progress_mode("always", false), ProgressMode::Always);
}

TEST(ProgressLine, OnATerminalEveryCallRewritesTheLine) {
  Harness h(ProgressMode::Auto, true);
  h.line.show(0, 4, "runs");
  h.now = 2;
  h.line.show(1, 4, "runs", 9.0);
  EXPECT_EQ(h.text,
            "\r  0/4 runs    0.0%  0 runs/min  elapsed 0s  eta ?   "   // nothing measured yet: the only "?"
            "\r  1/4 runs   25.0%  30 runs/min  elapsed 2s  eta 9s   ");
}

TEST(ProgressLine, ANoteStandsBesideTheCountNotInTheRate) {
  Harness h(ProgressMode::Auto, true);
  h.line.show(0, 40, "learners", std::nullopt, "(0/4 runs)");
  h.now = 10;
  h.line.show(20, 40, "learners", 10.0, "(1/4 runs)");  // a sweep's line: 20 learners in 10 s
  EXPECT_EQ(h.text,
            "\r  0/40 learners (0/4 runs)    0.0%  0 learners/min  elapsed 0s  eta ?   "
            "\r  20/40 learners (1/4 runs)   50.0%  120 learners/min  elapsed 10s  eta 10s   ");
}

TEST(ProgressLine, LearnersCarriedFromACheckpointAreCountedButNotInTheRate) {
  // A sweep resumed with 948 of 1000 learners in a checkpoint: its first report comes before
  // the run has read the checkpoint (0 done), the next with the 948 and 10 more in 10 s.
  Harness h(ProgressMode::Auto, true);
  h.line.show(0, 1000, "learners");
  h.now = 10;
  h.line.show(958, 1000, "learners", std::nullopt, "", 948);
  EXPECT_EQ(h.text.substr(h.text.rfind('\r')), "\r  958/1000 learners   95.8%  60 learners/min  elapsed 10s  eta 42s   ");
  // Carried learners already there at the first report do not count either.
  Harness again(ProgressMode::Auto, true);
  again.line.show(948, 1000, "learners", std::nullopt, "", 948);
  again.now = 10;
  again.line.show(950, 1000, "learners", std::nullopt, "", 948);
  EXPECT_EQ(again.text.substr(again.text.rfind('\r')),
            "\r  950/1000 learners   95.0%  12 learners/min  elapsed 10s  eta 4.2min   ");
}

TEST(FormatDuration, SecondsMinutesHours) {
  EXPECT_EQ(format_duration(42), "42s");
  EXPECT_EQ(format_duration(210), "3.5min");
  EXPECT_EQ(format_duration(4.5 * 3600), "4.5h");
}

}  // namespace
}  // namespace satsim::app
