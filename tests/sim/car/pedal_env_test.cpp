#include "sim/car/pedal_env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/numerical_error.h"
#include "sim/car/sensors.h"

namespace satsim::car {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A synthetic driver behind a lead cruising at the initial 25 m/s, for `duration_s`.
PedalEnvModel cruising(double duration_s) {
  PedalEnvModel m;
  m.lead.kind = LeadProfileSpec::Kind::Constant;
  m.lead.constant_speed_mps = 25.0;
  m.driver = SyntheticDriverParams{};
  m.duration_s = duration_s;
  return m;
}

// A lead standing still 5 m ahead of an ego at 20 m/s: contact within 2 s; the
// first contact ends the episode.
PedalEnvModel crash(double duration_s) {
  PedalEnvModel m = cruising(duration_s);
  m.scene.world.initial_gap_m = 5.0;
  m.scene.world.initial_speed_mps = 20.0;
  m.scene.world.on_collision = CollisionResponse::EndEpisode;
  m.lead.constant_speed_mps = 0.0;
  return m;
}

// Every physics step's state bin and segment index, and the episode starts seen.
struct Trace final : StepObserver {
  std::vector<std::int32_t> bins;
  std::vector<std::uint64_t> index;
  std::vector<double> episode_start_s;
  void on_step(const PhysicsStep& s) override {
    bins.push_back(s.record.state_bin);
    index.push_back(s.index);
    episode_start_s.push_back(s.episode_start_s);
  }
};

TEST(PedalEnv, ResetObservesTheSceneBeforeAnyStep) {
  const PedalEnvModel m = cruising(1.0);
  PedalEnv env(m);
  const PedalObservation o = env.reset({3, 4});
  const SensorReading at_rest = sense(m.scene.sensors, 40.0, 25.0, 25.0);
  EXPECT_EQ(o.state_bin, at_rest.state_bin);
  EXPECT_DOUBLE_EQ(o.headway_s, 1.6);  // 40 m at 25 m/s
  EXPECT_EQ(o.inverse_ttc_per_s, 0.0);
  EXPECT_EQ(o.ego_speed_mps, 25.0);
  EXPECT_EQ(o.lead_speed_mps, 25.0);
  EXPECT_EQ(o.gap_m, 40.0);
  EXPECT_EQ(o.pedal_position, env.sim().pedal_state().position);
  EXPECT_GT(o.pedal_position, 0.0);  // cruising takes some throttle
  EXPECT_EQ(o.foot_force_N, pedal_spring_force_N(m.scene.pedal, o.pedal_position));
  EXPECT_EQ(env.sim().params().seed, 3u);
  EXPECT_EQ(env.time_s(), 0.0);
}

TEST(PedalEnv, ADecisionEndsWhenTheMinimumHoldHasPassedAndTheBinChanged) {
  // 30 s with a braking lead so that bins change; every physics step's bin is traced.
  PedalEnvModel m = cruising(30.0);
  m.lead.kind = LeadProfileSpec::Kind::Sinusoid;
  m.lead.sinusoid = {25.0, 5.0, 8.0, 0.0};
  m.hold = {0.25, 1.0};  // 30 steps at least, 120 at most
  Trace trace;
  PedalEnv env(m, &trace);
  std::int32_t state = env.reset({1, 1}).state_bin;
  std::uint64_t first = 0;  // index of the decision's first physics step
  int by_bin = 0, by_cap = 0;
  while (!env.truncated()) {
    const PedalStep d = env.step(1);
    ASSERT_EQ(trace.bins.size(), first + d.steps);
    EXPECT_EQ(d.state, state);
    EXPECT_EQ(d.next.state_bin, trace.bins.back());
    if (d.complete) {
      ASSERT_FALSE(d.collision);
      // It ends at the first step past the minimum hold whose bin differs, or at the cap.
      const bool changed = d.next.state_bin != d.state;
      EXPECT_TRUE((d.steps >= 30 && changed) || d.steps == 120) << d.steps;
      for (std::uint64_t k = 30; k < d.steps; ++k) EXPECT_EQ(trace.bins[first + k - 1], d.state) << k;
      by_bin += changed && d.steps < 120 ? 1 : 0;
      by_cap += d.steps == 120 ? 1 : 0;
    }
    EXPECT_EQ(d.end_time_s, static_cast<double>(first + d.steps) * m.scene.world.dt_s);
    first += d.steps;
    state = d.next.state_bin;
  }
  EXPECT_GT(by_bin, 3);
  EXPECT_GT(by_cap, 3);
  EXPECT_EQ(env.physics_steps(), 3600u);
  for (std::size_t k = 0; k < trace.index.size(); ++k) EXPECT_EQ(trace.index[k], k);
}

TEST(PedalEnv, ACollisionThatEndsTheEpisodeTerminatesAndTheNextEpisodeRunsTheClockOn) {
  PedalEnvModel m = crash(10.0);
  m.reward.collision_penalty = 2.5;
  Trace trace;
  PedalEnv env(m, &trace);
  const PedalObservation start = env.reset({7, 8});
  PedalStep d = env.step(0);  // the decisions before the contact end as the bin changes
  while (!d.terminated && !d.truncated) d = env.step(0);
  EXPECT_TRUE(d.complete);
  EXPECT_TRUE(d.collision);
  EXPECT_TRUE(d.terminated);
  EXPECT_FALSE(d.truncated);
  EXPECT_EQ(d.penalty, -2.5);
  EXPECT_EQ(d.reward, 0.0);
  EXPECT_EQ(d.reinforcer, -2.5);
  EXPECT_LT(d.end_time_s, 2.0);  // contact at 1.33 s
  EXPECT_THROW((void)env.step(0), std::logic_error);  // the episode is over: reset first
  const PedalObservation again = env.reset();
  EXPECT_EQ(again.state_bin, start.state_bin);  // the same scene ...
  EXPECT_EQ(env.sim().params().seed, derive_seed(7, 1));  // ... with the next episode's draws
  EXPECT_EQ(env.time_s(), d.end_time_s);
  const PedalStep next = env.step(0);
  EXPECT_EQ(trace.episode_start_s.back(), d.end_time_s);
  const auto steps_before = static_cast<std::size_t>(std::llround(d.end_time_s / m.scene.world.dt_s));
  EXPECT_EQ(trace.index[steps_before], steps_before);  // the segment's step count runs on
  EXPECT_GT(next.end_time_s, d.end_time_s);
  EXPECT_THROW((void)PedalEnv(m).reset(), std::logic_error);  // no segment to continue
}

TEST(PedalEnv, TheSegmentsEndTruncatesAndDropsTheUnfinishedDecision) {
  PedalEnvModel m = cruising(1.0);
  m.hold = {10.0, 0.0};  // longer than the segment, no cap
  PedalEnv env(m);
  env.reset({1, 1});
  const PedalStep d = env.step(2);
  EXPECT_FALSE(d.complete);
  EXPECT_TRUE(d.truncated);
  EXPECT_FALSE(d.terminated);
  EXPECT_EQ(d.steps, 120u);
  EXPECT_EQ(d.reward, 0.0);
  EXPECT_EQ(d.penalty, 0.0);
  EXPECT_TRUE(env.truncated());
  EXPECT_THROW((void)env.step(0), std::logic_error);
}

TEST(PedalEnv, TheReinforcerPairHasNoHoles) {
  DecisionReward spec;
  spec.danger_penalty = 2.0;
  PedalStep d;
  d.comfort.workload_low = d.comfort.impedance_low = true;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.reward, 1.0);  // comfortable over its own steps
  EXPECT_EQ(d.penalty, 0.0);
  d.action = 2;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.reward, 1.0);  // a force the foot never felt as work ...
  d.force_off_gas = true;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.reward, 0.0);  // ... but acting on a foot off the gas earns nothing
  d.force_off_gas = false;
  d.comfort.workload_low = false;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.reward, 0.0);  // effort or reversals high
  EXPECT_EQ(d.reinforcer, 0.0);
  d.comfort.workload_low = true;
  d.danger_share = 0.25;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.penalty, -0.5);  // danger_penalty x share, and no reward beside it
  EXPECT_EQ(d.reward, 0.0);
  EXPECT_EQ(d.reinforcer, -0.5);
  d.collision = true;
  set_reinforcer(spec, d);
  EXPECT_EQ(d.penalty, -1.0);  // collision_penalty
  EXPECT_EQ(d.reinforcer, -1.0);
}

TEST(PedalEnv, SameSeedsSameDecisions) {
  PedalEnvModel m = cruising(20.0);
  m.lead.kind = LeadProfileSpec::Kind::RandomBraking;
  m.lead.random_braking.interval_min_s = m.lead.random_braking.interval_max_s = 5.0;
  auto run = [&](PedalSeeds seeds) {
    PedalEnv env(m);
    env.reset(seeds);
    std::vector<double> gaps;
    for (int a = 0; !env.truncated(); a = (a + 1) % 3) gaps.push_back(env.step(a).next.gap_m);
    return gaps;
  };
  EXPECT_EQ(run({1, 2}), run({1, 2}));
  EXPECT_NE(run({1, 2}), run({1, 3}));  // another lead
  EXPECT_NE(run({5, 2}), run({1, 2}));  // another driver noise
}

// Poisons one field of the `at`-th physics step (1-based) to reach the finite check.
class PoisonedEnv : public PedalEnv {
 public:
  PoisonedEnv(const PedalEnvModel& m, double StepRecord::*field, std::uint64_t at, double value)
      : PedalEnv(m), field_(field), at_(at), value_(value) {}

 private:
  const StepRecord& physics_step(CarFollowingSim& sim) override {
    const StepRecord& r = sim.step();
    if (++seen_ != at_) return r;
    copy_ = r;
    copy_.*field_ = value_;
    return copy_;
  }
  double StepRecord::*field_;
  std::uint64_t at_, seen_ = 0;
  double value_;
  StepRecord copy_;
};

// Drives the segment with no force (the next episode after a terminated step); the error, or "".
std::string segment_error(PedalEnv& env) {
  try {
    env.reset({1, 1});
    while (!env.truncated())
      if (const PedalStep d = env.step(0); d.terminated && !d.truncated) env.reset();
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

std::string poisoned(const PedalEnvModel& m, double StepRecord::*field, std::uint64_t at, double value) {
  PoisonedEnv env(m, field, at, value);
  return segment_error(env);
}

TEST(PedalEnv, ANonFiniteStepNamesTheSegmentTheSegmentTimeAndTheQuantity) {
  PedalEnvModel m = cruising(2.0);
  m.label = "training";
  // Step 30 of 1/120 s ends at 0.25 s.
  EXPECT_EQ(poisoned(m, &StepRecord::ego_speed_mps, 30, kNan), "training, t = 0.250 s: ego speed (ego_speed_mps) is nan");
  EXPECT_EQ(poisoned(m, &StepRecord::inverse_ttc_per_s, 120, std::numeric_limits<double>::infinity()),
            "training, t = 1.000 s: inverse TTC (inverse_ttc_per_s) is inf");
  EXPECT_EQ(poisoned(m, &StepRecord::gap_m, 240, kNan), "training, t = 2.000 s: gap (gap_m) is nan");  // the last step
  EXPECT_EQ(poisoned(m, &StepRecord::gap_m, 241, kNan), "");  // past the segment's end
  PedalEnv clean(m);
  EXPECT_EQ(segment_error(clean), "");
}

TEST(PedalEnv, TheFiniteCheckTellsSegmentTimeAcrossEpisodes) {
  // The first contact ends the episode well before 5 s; the error's time is the segment's,
  // not the restarted simulator's.
  PedalEnvModel m = crash(10.0);
  m.label = "subject 1, haptic segment";
  EXPECT_EQ(poisoned(m, &StepRecord::foot_force_N, 600, kNan),
            "subject 1, haptic segment, t = 5.000 s: foot force (foot_force_N) is nan");
}

}  // namespace
}  // namespace satsim::car
