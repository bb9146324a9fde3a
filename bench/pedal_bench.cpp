// Decisions per second of the pedal's training in C++, for bench/python_bench.py's PedalEnv
// comparison: train_pedal itself (runner/following/training.cpp: the env, its recorder with
// metrics and the 10 Hz training log) and the same loop without a recorder (what
// satsim.PedalEnv steps), on scenarios/following/default.toml's training segment, one hour
// simulated. Items per second = decisions per second on one core.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "config/scenario.h"
#include "learner/policy.h"
#include "learner/satisficing_learner.h"
#include "runner/following/env.h"
#include "runner/following/experiment.h"
#include "runner/following/training.h"
#include "sim/car/sensors.h"

namespace {

using namespace satsim;

const config::FollowingScenario& scenario() {
  static const auto s = std::get<config::FollowingScenario>(
      config::load_scenario(std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios/following/default.toml",
                            {{"simulation.train_duration_s", "3600"}, {"phases.run", "\"train\""}})
          .spec);
  return s;
}

void BM_TrainPedal(benchmark::State& state) {
  const auto trainer = runner::following_population(scenario())[0];
  std::uint64_t decisions = 0;
  for (auto _ : state) {
    const runner::TrainingResult r = runner::train_pedal(scenario(), trainer);
    decisions += r.decisions;
    benchmark::DoNotOptimize(r.tables.g_values().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(decisions));
}
BENCHMARK(BM_TrainPedal)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// train_pedal's loop with no observer on the env (the loop of examples/python/train_pedal.py).
void BM_TrainPedalNoRecorder(benchmark::State& state) {
  const config::FollowingScenario& s = scenario();
  const auto trainer = runner::following_population(s)[0];
  const auto actions = static_cast<std::uint32_t>(s.pedal.haptic_forces_N.size());
  std::uint64_t decisions = 0;
  for (auto _ : state) {
    learner::SatisficingLearner learner(car::kStateCount, actions, s.learner.params);
    learner::TryEveryActionFirst behaviour(car::kStateCount, actions,
                                           static_cast<std::uint32_t>(s.learner.min_tries_per_action));
    Rng rng(runner::following_learner_seed(s));
    const car::PedalEnvModel model = runner::training_env_model(s, trainer);
    car::PedalEnv env(model);
    auto st = static_cast<learner::StateId>(env.reset(runner::training_seeds(s, trainer)).state_bin);
    std::uint64_t n = 0;
    while (!env.truncated()) {
      const learner::ActionId a = behaviour(learner, st, rng);
      const car::PedalStep d = env.step(static_cast<std::int32_t>(a));
      if (d.complete) {
        learner.begin_epoch(n++);
        learner.update(st, a, d.reinforcer, static_cast<learner::StateId>(d.next.state_bin),
                       d.collision || d.terminated, rng);
      }
      if (d.truncated) break;
      st = static_cast<learner::StateId>(d.terminated ? env.reset().state_bin : d.next.state_bin);
    }
    decisions += n;
    benchmark::DoNotOptimize(learner.tables().g_values().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(decisions));
}
BENCHMARK(BM_TrainPedalNoRecorder)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
