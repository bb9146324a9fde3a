// Throughput of the car-following physics: one lead/follower pair, headless, at the
// default 1/120 s step. Reports simulated seconds per wall-clock second ("sim_s_per_s",
// real time: on a shared machine compare with the CPU column).

#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/rng.h"
#include "sim/car/lead_controller.h"
#include "sim/car/lead_profile.h"
#include "sim/car/road_world.h"

namespace {

using namespace satsim::car;

constexpr double kSimulated_s = 60.0;

// One iteration: build the pair and drive 60 simulated seconds, the lead on its controller
// (seeded random braking), the ego on a simple gap-keeping law.
void BM_RoadWorldPair(benchmark::State& state) {
  satsim::Rng rng(7);
  const LeadProfile profile = LeadProfile::random_braking(RandomBrakingParams{}, rng);
  const WorldParams w;
  const VehicleParams v;
  for (auto _ : state) {
    RoadWorld world(w, v, v);
    LeadController lead(LeadControllerParams{}, v, w.dt_s);
    const int steps = static_cast<int>(kSimulated_s / w.dt_s + 0.5);
    for (int i = 0; i < steps; ++i) {
      world.set_controls(VehicleId::Lead, lead.control(profile, world.time_s(), world.state(VehicleId::Lead)));
      const double u = 0.2 + 0.05 * (world.bumper_gap_m() - 40.0) +
                       0.5 * (world.state(VehicleId::Lead).speed_mps - world.state(VehicleId::Ego).speed_mps);
      world.set_controls(VehicleId::Ego, u >= 0.0 ? VehicleControls{std::min(u, 1.0), 0.0}
                                                  : VehicleControls{0.0, std::min(-u, 1.0)});
      world.step();
    }
    benchmark::DoNotOptimize(world.transform_hash());
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(kSimulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RoadWorldPair)->Unit(benchmark::kMillisecond)->UseRealTime();

// Step cost alone, on a world that is already running (no construction in the loop).
void BM_RoadWorldStep(benchmark::State& state) {
  const WorldParams w;
  const VehicleParams v;
  RoadWorld world(w, v, v);
  world.set_controls(VehicleId::Lead, {0.1, 0.0});
  world.set_controls(VehicleId::Ego, {0.1, 0.0});
  for (auto _ : state) world.step();
  state.counters["sim_s_per_s"] =
      benchmark::Counter(w.dt_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RoadWorldStep)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
