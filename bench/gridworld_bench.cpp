// Environment steps per second of each algorithm in the real 16x16 corridor world:
// one learner trained end to end (learning epochs, test trials, the exploration-set
// bookkeeping), i.e. the inner loop of `satsim run` and `satsim bench paper`.
// Items per second = environment steps per second on one core.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "config/scenario.h"
#include "runner/gridworld/experiment.h"

namespace {

using satsim::learner::Algorithm;

const satsim::config::GridScenario& scenario() {
  static const auto s = std::get<satsim::config::GridScenario>(
      satsim::config::load_scenario(std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios/gridworld/corridors.toml",
                                    {{"experiment.epochs", "2000"}, {"world.rc", "0.9"}})
          .spec);
  return s;
}

void BM_TrainOneLearner(benchmark::State& state) {
  const auto algorithm = static_cast<Algorithm>(state.range(0));
  const auto worlds = satsim::runner::build_worlds(scenario());
  std::uint64_t steps = 0, seed = 1;
  for (auto _ : state) {
    const auto trace = satsim::runner::run_learner(algorithm, worlds[0], scenario(), seed++);
    steps += trace.env_steps;
    benchmark::DoNotOptimize(trace.path_length.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
  state.SetLabel(std::string(satsim::learner::algorithm_name(algorithm)));
}

BENCHMARK(BM_TrainOneLearner)
    ->DenseRange(static_cast<int>(Algorithm::Satisficing), static_cast<int>(Algorithm::NormalizedBoltzmann))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
