#include "config/following_scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "config/scenario.h"
#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

FollowingScenario load_text(const std::string& text, const std::vector<Override>& ov = {}) {
  return std::get<FollowingScenario>(load_scenario_text(text, "f.toml", kScenarios / "following", ov).spec);
}

std::string error_of(const std::string& text, const std::vector<Override>& ov = {}) {
  return test::input_error_of([&] { load_text(text, ov); });
}

const std::string kMode = "mode = \"car_following\"\n";

TEST(FollowingScenario, DefaultsAreSection5s) {
  const FollowingScenario s = load_text(kMode);
  EXPECT_EQ(s.learner.params.alpha.kind, learner::AlphaSchedule::Kind::Constant);
  EXPECT_EQ(s.learner.params.alpha.constant_alpha, 0.1);
  EXPECT_EQ(s.learner.params.initial_value, 1.0);
  EXPECT_EQ(s.learner.train_hold_s, 0.66);
  EXPECT_EQ(s.learner.test_hold_s, 0.25);
  EXPECT_EQ(s.simulation.train_duration_s, 900.0);
  EXPECT_EQ(s.simulation.test_duration_s, 600.0);
  EXPECT_EQ(s.phases.subjects, 12);
  EXPECT_TRUE(s.phases.subjects_distracted);
  EXPECT_TRUE(s.phases.common_seeds);
  EXPECT_EQ(s.phases.danger_headway_s, 0.7);
  EXPECT_EQ(s.world.dt_s, 1.0 / 120.0);
  EXPECT_EQ(s.world.on_collision, car::CollisionResponse::ResetGap);
  EXPECT_EQ(s.pedal.haptic_forces_N, (std::array<double, 3>{0.0, 10.0, 25.0}));
  EXPECT_EQ(s.output.log_rate_hz, 10.0);
  EXPECT_EQ(s.phases.run, PhaseSpec::Run::All);
}

TEST(FollowingScenario, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(kScenarios / "following")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    const LoadedScenario l = load_scenario(e.path());
    EXPECT_TRUE(std::holds_alternative<FollowingScenario>(l.spec));
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(FollowingScenario, ErrorsNameFileLineColumnAndKey) {
  EXPECT_EQ(error_of("mode = \"cars\"\n"), "f.toml:1:8: mode: must be one of gridworld, car_following, got 'cars'");
  EXPECT_EQ(error_of(kMode + "[simulation]\ndt_s = 0.1\n"),
            "f.toml:3:8: simulation.dt_s: must be in (0, 0.05], got 0.1");
  EXPECT_EQ(error_of(kMode + "[simulation]\ntrain_duration_s = \"long\"\n"),
            "f.toml:3:20: simulation.train_duration_s: must be a number, got a string");
  EXPECT_EQ(error_of(kMode + "[simulation]\ndt_s = 0.01\nphysics_hz = 100\n"),
            "f.toml:4:14: simulation.physics_hz: give dt_s or physics_hz, not both");
  EXPECT_EQ(error_of(kMode + "[road]\ngap = 3\n"), "f.toml:3:7: road.gap: unknown key");
  EXPECT_EQ(error_of(kMode + "[road]\non_collision = \"bounce\"\n"),
            "f.toml:3:16: road.on_collision: must be one of end_episode, reset_gap, got 'bounce'");
  EXPECT_EQ(error_of(kMode + "[lead]\nprofile = \"schedule\"\n"),
            "f.toml:2:1: lead.times_s: profile \"schedule\" needs times_s and speeds_mps (or trace_file)");
  EXPECT_EQ(error_of(kMode + "[lead]\nprofile = \"schedule\"\ntimes_s = [0, 10]\nspeeds_mps = [20]\n"),
            "f.toml:5:14: lead.speeds_mps: must have as many values as times_s");
  EXPECT_EQ(error_of(kMode + "[lead.random_braking]\ndecel_min_mps2 = 5\ndecel_max_mps2 = 2\n"),
            "f.toml:4:18: lead.random_braking.decel_max_mps2: must be >= decel_min_mps2");
  EXPECT_EQ(error_of(kMode + "[drivers.population]\ntime_headway_s = [2.0, 1.0]\n"),
            "f.toml:3:18: drivers.population.time_headway_s: lo must not exceed hi");
  EXPECT_EQ(error_of(kMode + "[drivers.population]\ntime_headway_s = [1.0]\n"),
            "f.toml:3:18: drivers.population.time_headway_s: must be [lo, hi], got 1 numbers");
  EXPECT_EQ(error_of(kMode + "[drivers]\ntrainer = \"scripted\"\n"),
            "f.toml:3:11: drivers.trainer: \"scripted\" needs a [drivers.scripted] table with the pedal trace");
  EXPECT_EQ(error_of(kMode + "[drivers.scripted]\ntime_s = [0]\npedal = [0.2]\n"),
            "f.toml:2:1: drivers.scripted: is only used with drivers.trainer = \"scripted\"");
  EXPECT_EQ(error_of(kMode + "[drivers]\ntrainer = \"scripted\"\n[drivers.scripted]\ntime_s = [0, 1]\npedal = [0.2, 1.5]\n"),
            "f.toml:6:9: drivers.scripted.pedal: must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of(kMode + "[pedal]\nhaptic_forces_N = [0, 10]\n"),
            "f.toml:3:19: pedal.haptic_forces_N: must have 3 numbers, got 2");
  EXPECT_EQ(error_of(kMode + "[pedal]\nhaptic_forces_N = [5, 10, 25]\n"),
            "f.toml:3:19: pedal.haptic_forces_N: the first level is \"no force\" and must be 0");
  EXPECT_EQ(error_of(kMode + "[learner]\nalgorithm = \"softmax\"\n"),
            "f.toml:3:13: learner.algorithm: must be one of satisficing, got 'softmax'");
  EXPECT_EQ(error_of(kMode + "[learner]\nalpha = 0\n"), "f.toml:3:9: learner.alpha: must be in (0, 1], got 0");
  EXPECT_EQ(error_of(kMode + "[learner]\nheadway_edges_s = [1, 2, 3, 4, 5, 6, 8, 7]\n"),
            "f.toml:3:19: learner.headway_edges_s: must be strictly increasing");
  EXPECT_EQ(error_of(kMode + "[learner]\nmax_hold_s = 0.5\n"),
            "f.toml:3:14: learner.max_hold_s: must be 0 (no cap) or at least train_hold_s and test_hold_s");
  EXPECT_EQ(error_of(kMode + "[phases]\nrun = \"test\"\n"),
            "f.toml:3:7: phases.run: \"test\" needs a policy (phases.policy or --policy FILE)");
  const std::string long_name(300, 'x');  // longer than a file name may be: an input error, not a crash
  EXPECT_EQ(error_of(kMode + "[phases]\npolicy = \"" + long_name + "\"\n"),
            "f.toml:3:10: phases.policy: File name too long: " + (kScenarios / "following" / long_name).string());
  EXPECT_EQ(error_of(kMode + "[phases.test]\nsubjects = 0\n"),
            "f.toml:3:12: phases.test.subjects: must be in [1, 1000], got 0");
  EXPECT_EQ(error_of(kMode + "[reward]\neffort_low_N = -1\n"),
            "f.toml:3:16: reward.effort_low_N: must be > 0, got -1");
  EXPECT_EQ(error_of(kMode + "[render]\ncamera = \"drone\"\n"),
            "f.toml:3:10: render.camera: must be one of chase, side, top, got 'drone'");
  EXPECT_EQ(error_of(kMode + "[simulation]\ntest_duration_s = 4000\n"),
            "f.toml:1:1: lead: random_braking.horizon_s (3600 s) must cover the longest segment (4000 s)");
}

TEST(FollowingScenario, OverridesAreValidatedLikeTheFile) {
  EXPECT_EQ(load_text(kMode, {{"learner.gamma", "0.5"}}).learner.params.gamma, 0.5);
  EXPECT_EQ(load_text(kMode, {{"phases.test.subjects", "3"}}).phases.subjects, 3);
  EXPECT_EQ(error_of(kMode, {{"learner.gamma", "2"}}), "<command line>: learner.gamma: must be in [0, 1], got 2");
  EXPECT_EQ(error_of(kMode, {{"learner.gama", "0.5"}}), "<command line>: learner.gama: unknown key (did you mean 'gamma'?)");
  EXPECT_EQ(error_of(kMode, {{"road.on_collision", "bounce"}}),
            "<command line>: road.on_collision: must be one of end_episode, reset_gap, got 'bounce'");
}

TEST(FollowingScenario, Section5DeparturesAreOffByDefaultAndRoundTrip) {
  const FollowingScenario d = load_text(kMode);
  EXPECT_EQ(d.phases.train.time_headway_s, 0.0);  // the trainer's own draw
  EXPECT_EQ(d.reward.danger_penalty, 0.0);  // collisions only (Section 5.1)
  EXPECT_EQ(d.learner.min_tries_per_action, 0);  // the strongly satisficing set from the first try
  EXPECT_EQ(d.learner.seed, 0u);                  // derived from the root seed
  const std::string text = kMode +
                           "[phases.train]\ntime_headway_s = 0.8\n[reward]\ndanger_penalty = 0.5\n"
                           "[learner]\nmin_tries_per_action = 3\nseed = 7\n";
  const FollowingScenario s = load_text(text);
  EXPECT_EQ(s.phases.train.time_headway_s, 0.8);
  EXPECT_EQ(s.reward.danger_penalty, 0.5);
  EXPECT_EQ(s.learner.min_tries_per_action, 3);
  EXPECT_EQ(s.learner.seed, 7u);
  const std::string effective = effective_scenario_toml(ScenarioSpec{s});
  EXPECT_NE(effective.find("time_headway_s = 0.8"), std::string::npos);
  EXPECT_NE(effective.find("danger_penalty = 0.5"), std::string::npos);
  EXPECT_NE(effective.find("min_tries_per_action = 3"), std::string::npos);
  EXPECT_EQ(error_of(kMode + "[learner]\nmin_tries_per_action = 101\n"),
            "f.toml:3:24: learner.min_tries_per_action: must be in [0, 100], got 101");
  EXPECT_EQ(error_of(kMode + "[reward]\ndanger_penalty = -1\n"),
            "f.toml:3:18: reward.danger_penalty: must be in [0, 1000000], got -1");
  EXPECT_EQ(error_of(kMode + "[phases.train]\ntime_headway_s = 6\n"),
            "f.toml:3:18: phases.train.time_headway_s: must be in [0, 5], got 6");
}

TEST(FollowingScenario, EffectiveScenarioRoundTripsExactly) {
  for (const char* name : {"default.toml", "section5.toml", "stress.toml", "replay.toml"}) {
    SCOPED_TRACE(name);
    const LoadedScenario a = load_scenario(kScenarios / "following" / name, {{"learner.gamma", "0.9"}});
    const std::string text = effective_scenario_toml(a.spec);
    const LoadedScenario b = load_scenario_text(text, "effective.toml", "/nonexistent");
    EXPECT_EQ(effective_scenario_toml(b.spec), text);
    const auto& fa = std::get<FollowingScenario>(a.spec);
    const auto& fb = std::get<FollowingScenario>(b.spec);
    EXPECT_EQ(fb.learner.params.gamma, 0.9);
    EXPECT_EQ(fb.world.dt_s, fa.world.dt_s);
    EXPECT_EQ(fb.drivers.scripted.pedal_trace.size(), fa.drivers.scripted.pedal_trace.size());
    EXPECT_EQ(fb.expectations, fa.expectations);
  }
}

const std::string kScripted = kMode + "[drivers]\ntrainer = \"scripted\"\n[drivers.scripted]\n";

TEST(FollowingScenario, ScriptedSettingsAreRangeCheckedAtTheirKeys) {
  const std::string trace = "time_s = [0, 1]\npedal = [0.2, 0.3]\n";
  // A zero time constant divided the speed error by zero before it was checked.
  EXPECT_EQ(error_of(kScripted + trace + "speed_time_constant_s = 0\n"),
            "f.toml:7:25: drivers.scripted.speed_time_constant_s: must be in (0, 60], got 0");
  EXPECT_EQ(error_of(kScripted + trace + "max_accel_mps2 = -1\n"),
            "f.toml:7:18: drivers.scripted.max_accel_mps2: must be in (0, 10], got -1");
  EXPECT_EQ(error_of(kScripted + trace + "foot_transfer_s = nan\n"),
            "f.toml:7:19: drivers.scripted.foot_transfer_s: must be a finite number, got nan");
  EXPECT_EQ(error_of(kScripted + trace + "tracking_stiffness_Npm = 0\n"),
            "f.toml:7:26: drivers.scripted.tracking_stiffness_Npm: must be in (0, 100000], got 0");
  EXPECT_EQ(error_of(kScripted + trace + "tracking_damping_Nspm = -5\n"),
            "f.toml:7:25: drivers.scripted.tracking_damping_Nspm: must be in [0, 10000], got -5");
  EXPECT_EQ(error_of(kScripted + "time_s = [0, 10]\nspeed_mps = [20]\n"),
            "f.toml:6:13: drivers.scripted.speed_mps: must have as many values as time_s");
  EXPECT_EQ(error_of(kScripted + "time_s = [0, 10]\nspeed_mps = [20, 25]\npedal = [0.1, 0.2]\n"),
            "f.toml:7:9: drivers.scripted.pedal: give speed_mps or a pedal trace, not both");
}

TEST(FollowingScenario, ScriptedSpeedScheduleAndSettingsRoundTrip) {
  const FollowingScenario s = load_text(kScripted +
                                        "time_s = [0, 10, 20]\nspeed_mps = [25, 20, 25]\n"
                                        "speed_time_constant_s = 1.5\nmax_accel_mps2 = 1.2\nfoot_transfer_s = 0.3\n"
                                        "brake_margin_mps2 = 0.2\ntracking_stiffness_Npm = 15000\n"
                                        "tracking_damping_Nspm = 200\n");
  const car::ScriptedDriverParams& p = s.drivers.scripted;
  ASSERT_EQ(p.kind, car::ScriptedDriverParams::Kind::SpeedSchedule);
  ASSERT_EQ(p.speed_schedule.size(), 3u);
  EXPECT_EQ(p.speed_schedule[1].time_s, 10.0);
  EXPECT_EQ(p.speed_schedule[1].speed_mps, 20.0);
  EXPECT_EQ(p.speed_time_constant_s, 1.5);
  EXPECT_EQ(p.max_accel_mps2, 1.2);
  EXPECT_EQ(p.foot_transfer_s, 0.3);
  EXPECT_EQ(p.brake_margin_mps2, 0.2);
  EXPECT_EQ(p.tracking_foot.stiffness_Npm, 15000.0);
  EXPECT_EQ(p.tracking_foot.damping_Nspm, 200.0);
  const std::string text = effective_scenario_toml(s);
  const auto back = std::get<FollowingScenario>(load_scenario_text(text, "effective.toml", "/nonexistent").spec);
  EXPECT_EQ(effective_scenario_toml(back), text);
  EXPECT_EQ(back.drivers.scripted.speed_schedule.size(), 3u);
  EXPECT_EQ(back.drivers.scripted.tracking_foot.stiffness_Npm, 15000.0);
}

TEST(FollowingScenario, ScriptedTrainerReadsTheShippedTrace) {
  const LoadedScenario l = load_scenario(kScenarios / "following" / "replay.toml");
  const auto& s = std::get<FollowingScenario>(l.spec);
  ASSERT_EQ(s.drivers.trainer, DriversSpec::Trainer::Scripted);
  ASSERT_GT(s.drivers.scripted.pedal_trace.size(), 100u);
  EXPECT_EQ(s.drivers.scripted.pedal_trace.front().time_s, 0.0);
}

}  // namespace
}  // namespace satsim::config
