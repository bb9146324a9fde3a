// The segment recorder (runner/following/recorder.h) on hand-made physics steps: which steps
// a log rate keeps, log times in segment time, metrics over every step at the model's threshold.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "runner/following/recorder.h"

namespace satsim::runner {
namespace {

// A 0.1 s segment of 0.01 s physics steps (10 steps).
car::PedalEnvModel model() {
  car::PedalEnvModel m;
  m.scene.world.dt_s = 0.01;
  m.duration_s = 0.1;
  return m;
}

// Feeds steps 0..n-1 of one episode that began at segment time 0; step i's record has
// time_s = i * 0.01 and headway i.
void feed(SegmentRecorder& rec, int n) {
  const car::ComfortMeasures comfort;
  for (int i = 0; i < n; ++i) {
    car::StepRecord r;
    r.time_s = i * 0.01;
    r.headway_s = i;
    rec.on_step({r, comfort, static_cast<std::uint64_t>(i), 0.0});
  }
}

// The data rows of a log, without the header.
std::vector<std::string> rows(const std::string& log) {
  std::vector<std::string> out;
  std::size_t at = log.find('\n') + 1;
  while (at < log.size()) {
    const std::size_t end = log.find('\n', at);
    out.push_back(log.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// The first field (time_s) of each row.
std::vector<std::string> times(const std::string& log) {
  std::vector<std::string> out;
  for (const auto& r : rows(log)) out.push_back(r.substr(0, r.find(',')));
  return out;
}

TEST(SegmentRecorder, ALogRateKeepsEveryNthStepFromTheFirst) {
  // 25 Hz at dt 0.01 s: round(1 / (25 * 0.01)) = 4 steps a row -> steps 0, 4, 8 of 10.
  SegmentRecorder rec(model(), 25.0, true);
  feed(rec, 10);
  const std::string log = rec.take_log();
  EXPECT_EQ(log.rfind("time_s,lead_position_m,ego_position_m,", 0), 0u) << log.substr(0, 80);
  EXPECT_EQ(times(log), (std::vector<std::string>{"0", "0.04", "0.08"}));
}

TEST(SegmentRecorder, ARateIsRoundedToWholeStepsAndNeverBelowOne) {
  // 30 Hz: 1 / 0.3 = 3.33 -> every 3 steps: 0, 3, 6, 9.
  SegmentRecorder thirty(model(), 30.0, true);
  feed(thirty, 10);
  EXPECT_EQ(times(thirty.take_log()), (std::vector<std::string>{"0", "0.03", "0.06", "0.09"}));
  // 0 Hz means every step; 1000 Hz is above the 100 Hz physics rate: round(0.1) = 0, kept at 1.
  for (const double hz : {0.0, 1000.0}) {
    SegmentRecorder rec(model(), hz, true);
    feed(rec, 3);
    EXPECT_EQ(times(rec.take_log()), (std::vector<std::string>{"0", "0.01", "0.02"})) << hz << " Hz";
  }
}

TEST(SegmentRecorder, LoggedTimesAreSegmentTimesAcrossEpisodes) {
  // A step 0.05 s into an episode that began 2.5 s into the segment is logged at 2.55 s;
  // the other columns as the record holds them ("%.9g", integers as integers).
  SegmentRecorder rec(model(), 0.0, true);
  car::StepRecord r;
  r.time_s = 0.05;
  r.gap_m = 12.5;
  r.headway_s = 0.4;
  r.state_bin = 3;
  r.action = 2;
  rec.on_step({r, car::ComfortMeasures{}, 5, 2.5});
  EXPECT_EQ(rows(rec.take_log()),
            (std::vector<std::string>{"2.55,0,0,0,0,0,0,12.5,0.4,0,0,0,3,0,0,0,0,2,0,1,0"}));
  EXPECT_EQ(r.time_s, 0.05);  // the simulator's record is left in episode time
}

TEST(SegmentRecorder, WithoutALogTheMetricsStillCountEveryStep) {
  SegmentRecorder rec(model(), 25.0, false);
  feed(rec, 10);
  EXPECT_EQ(rec.take_log(), "");
  const SegmentMetrics m = rec.metrics();
  EXPECT_EQ(m.steps, 10u);              // all ten, not the three a 25 Hz log keeps
  EXPECT_DOUBLE_EQ(m.duration_s, 0.1);  // 10 * 0.01
  EXPECT_DOUBLE_EQ(m.mean_headway_s, 4.5);  // (0 + 1 + ... + 9) / 10
}

TEST(SegmentRecorder, DangerIsCountedAtTheModelsThreshold) {
  // Headways 0..9 s: below the default 0.7 s only step 0; below 3 s, steps 0, 1, 2.
  SegmentRecorder by_default(model(), 0.0, false);
  feed(by_default, 10);
  EXPECT_EQ(by_default.metrics().danger_steps, 1u);
  car::PedalEnvModel m = model();
  m.reward.danger_headway_s = 3.0;
  SegmentRecorder wide(m, 0.0, false);
  feed(wide, 10);
  EXPECT_EQ(wide.metrics().danger_steps, 3u);  // 3 is not below 3
  EXPECT_DOUBLE_EQ(wide.metrics().danger_fraction, 0.3);
}

}  // namespace
}  // namespace satsim::runner
