// The up-front estimates of config/resource_estimate.h, with numbers computed by hand,
// and the located refusals of scenarios that cannot fit.
#include "config/resource_estimate.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "config/scenario.h"
#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

std::string error_of(const std::string& text, const std::filesystem::path& base = kScenarios / "gridworld") {
  return test::input_error_of([&] { (void)load_scenario_text(text, "s.toml", base); });
}

TEST(GridMemoryEstimate, CountsTracesCurvesTablesAndWorldsByHand) {
  const auto s = std::get<GridScenario>(load_scenario_text(R"(mode = "gridworld"
[world.random]
width = 10
height = 10
worlds = 3
obstacles = 0
[learner]
algorithms = ["satisficing", "greedy"]
[experiment]
learners = 5
epochs = 100
test_every = 10
)", "s.toml", "/nonexistent").spec);
  const GridMemoryEstimate m = estimate_grid_memory(s);
  EXPECT_EQ(m.test_points, 10);
  EXPECT_EQ(m.learners, 15);
  EXPECT_EQ(m.traces, 4 * 15 * (32 * 10 + 256));  // (2 algorithms + 2) x 15 learners x 576 = 34560
  EXPECT_EQ(m.curves, 2 * 4 * 10 * 256);          // 2 algorithms x (3 worlds + 1) x 10 points = 20480
  EXPECT_EQ(m.tables, 3 * 100 * 64);              // learner 0 of each algorithm + one in training
  EXPECT_EQ(m.worlds, 3 * 100 * 40);
  EXPECT_EQ(m.total(), 34560 + 20480 + 19200 + 12000);
  EXPECT_EQ(m.learning_epochs, 2 * 15 * 100);  // work, not counted in the memory total
}

TEST(FollowingEstimate, CountsStepsAndLogRowsByHand) {
  const auto s = std::get<FollowingScenario>(load_scenario_text(R"(mode = "car_following"
[simulation]
dt_s = 0.0125
train_duration_s = 100
test_duration_s = 50
[phases.test]
subjects = 3
[output]
log_rate_hz = 10
)", "f.toml", kScenarios / "following").spec);
  const FollowingEstimate e = estimate_following(s);
  EXPECT_EQ(e.train_steps, 8000);           // 100 s / 0.0125 s
  EXPECT_EQ(e.test_steps, 2 * 3 * 4000);    // two segments of 50 s per subject
  // A row every 8 steps (10 Hz at 80 Hz), plus the header and one spare per log.
  EXPECT_EQ(e.log_rows, (8000 / 8 + 2) + 6 * (4000 / 8 + 2));
  EXPECT_EQ(e.memory, 4014 * 400);
}

TEST(BytesText, RoundsToTheLargestUnit) {
  EXPECT_EQ(bytes_text(100), "100 B");
  EXPECT_EQ(bytes_text(1536), "1.5 KiB");
  EXPECT_EQ(bytes_text(kMemoryBudgetBytes), "16.0 GiB");
  EXPECT_EQ(bytes_text(300.0 * 1024 * 1024), "300 MiB");
}

TEST(ResourceCheck, RefusesTraceMemoryAtTheKeyThatDrivesIt) {
  // 10^8 test points x 100 learners x 3 values: about 3 TiB of traces.
  const std::string e = error_of(R"(mode = "gridworld"
[world]
map = "../maps/figure1.txt"
[experiment]
epochs = 100000000
test_every = 1
)");
  EXPECT_EQ(e.rfind("s.toml:6:14: experiment.test_every: the run would need about ", 0), 0u) << e;
  EXPECT_NE(e.find("100000000 test points"), std::string::npos) << e;
  EXPECT_NE(e.find("satsim runs at most 16.0 GiB (our choice)"), std::string::npos) << e;
}

TEST(ResourceCheck, AcceptsTheSameRunWithFewerTestPoints) {
  EXPECT_EQ(error_of(R"(mode = "gridworld"
[world]
map = "../maps/figure1.txt"
[experiment]
epochs = 100000000
test_every = 1000
)"), test::kNoError);
}

TEST(ResourceCheck, RefusesLearningEpochsBeyondTheWorkBoundWhateverTheMemory) {
  // 2000 learners x 10^8 epochs = 2 x 10^11 > 10^11, with only 100 test points kept (a few MiB).
  const std::string run = R"(mode = "gridworld"
[world]
map = "../maps/figure1.txt"
[learner]
algorithms = ["greedy"]
[experiment]
epochs = 100000000
learners = LEARNERS
test_every = 1000000
)";
  const auto with = [&](const char* learners) {
    std::string t = run;
    return error_of(t.replace(t.find("LEARNERS"), 8, learners));
  };
  EXPECT_EQ(with("2000"),
            "s.toml:7:10: experiment.epochs: the run would take 2e+11 learning epochs (1 algorithm x 2000 learners "
            "(worlds x experiment.learners) x 100000000 epochs), each at least one step; at most 1e+11 "
            "(scenarios/README.md, \"Resource limits\")");
  EXPECT_EQ(with("1000"), test::kNoError);  // exactly 10^11: the bound is inclusive
}

TEST(ResourceCheck, RefusesAWorldTooLargeToDrawUnlessPicturesAreOff) {
  const std::string world = "mode = \"gridworld\"\n[world.random]\nwidth = 1009\nheight = 16\nobstacles = 0\n";
  EXPECT_EQ(error_of(world), "s.toml:3:9: world.random.width: a world of 1009 x 16 cells is too large to draw "
                             "(pictures fit worlds up to 1008 x 1016); set [output] pictures = false or tables = "
                             "\"none\"");
  EXPECT_EQ(error_of(world + "[output]\npictures = false\n"), test::kNoError);
  EXPECT_EQ(error_of(world + "[output]\ntables = \"none\"\n"), test::kNoError);
  EXPECT_EQ(error_of("mode = \"gridworld\"\n[world.random]\nwidth = 1008\nheight = 1016\nobstacles = 0\n"),
            test::kNoError);
}

TEST(ResourceCheck, RefusesCarFollowingRunsBeyondTheStepBoundOrTheLogMemory) {
  const auto following = kScenarios / "following";
  // 10^12 s at 120 Hz: 1.2e14 steps.
  const std::string steps = error_of("mode = \"car_following\"\n[lead]\nprofile = \"constant\"\n"
                                     "[simulation]\ntrain_duration_s = 1e12\n", following);
  EXPECT_EQ(steps.rfind("s.toml:5:20: simulation.train_duration_s: the run would simulate about 1.2e+14 steps", 0),
            0u) << steps;
  // 10^6 s with a row every step: 1.2e8 rows, about 45 GiB.
  const std::string logs = error_of("mode = \"car_following\"\n[lead]\nprofile = \"constant\"\n"
                                    "[simulation]\ntrain_duration_s = 1e6\n[output]\nlog_rate_hz = 0\n", following);
  EXPECT_EQ(logs.rfind("s.toml:7:15: output.log_rate_hz: the run would need about ", 0), 0u) << logs;
  EXPECT_EQ(error_of("mode = \"car_following\"\n[lead]\nprofile = \"constant\"\n"
                     "[simulation]\ntrain_duration_s = 1e6\n", following), test::kNoError);
}

TEST(ResourceCheck, RefusesLeadProfilesOfTooManyKnots) {
  const auto following = kScenarios / "following";
  // 3600 s of random braking at least every 1e-6 s: 1 + 4 x 3.6e9 knots.
  EXPECT_EQ(error_of("mode = \"car_following\"\n[lead.random_braking]\ninterval_min_s = 1e-6\n", following),
            "s.toml:3:18: lead.random_braking.interval_min_s: the lead profile would lay out about 1.44e+10 speed "
            "knots (4 x horizon_s / interval_min_s); satsim lays out at most 10000000 (our choice)");
  // A stop-and-go cycle of 1e-300 s (no ramps: high = low speed) would never reach the horizon.
  EXPECT_NE(error_of("mode = \"car_following\"\n[lead]\nprofile = \"stop_and_go\"\n[lead.stop_and_go]\n"
                     "cruise_s = 1e-300\nstop_s = 0\nlow_speed_mps = 15\n", following)
                .find("lead.stop_and_go.cruise_s: the lead profile would lay out about "),
            std::string::npos);
  const auto s = std::get<FollowingScenario>(
      load_scenario_text("mode = \"car_following\"\n[lead]\nprofile = \"stop_and_go\"\n", "f.toml", following).spec);
  // Defaults: 15 -> 0 m/s at 2 and 1.5 m/s^2 (7.5 + 10 s of ramps), 20 s cruise, 5 s stop: 42.5 s a cycle.
  EXPECT_EQ(estimate_following(s).lead_knots, 1 + 4 * std::ceil(3600 / 42.5));
}

TEST(ResourceCheck, RefusesRenderedSegmentsOfTooManyOrOddSnapshots) {
  const auto following = kScenarios / "following";
  const std::string base = "mode = \"car_following\"\n[simulation]\ntest_duration_s = 600\n[render]\nenabled = true\n";
  // Two 600 s segments of one subject, a snapshot every 0.1 s: 2 x 6001.
  EXPECT_EQ(error_of(base + "every_s = 0.1\n", following),
            "s.toml:6:11: render.every_s: a snapshot every 0.1 s is about 12002 snapshots of the rendered segments; "
            "satsim draws at most 10000 (our choice)");
  EXPECT_EQ(error_of(base + "every_s = 0.125\n", following), test::kNoError);  // 2 x 4801
  EXPECT_EQ(error_of(base + "width = 16\nheight = 8192\n", following),
            "s.toml:7:10: render.height: a snapshot of 16 x 8192 px is out of proportion: the height must be within "
            "width / 20 .. 3 x width");
}

}  // namespace
}  // namespace satsim::config
