// Throughput of the car-following physics: one lead/follower pair, headless, at the
// default 1/120 s step. Reports simulated seconds per wall-clock second ("sim_s_per_s",
// real time: on a shared machine compare with the CPU column).

#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/rng.h"
#include "sim/car/car_following_sim.h"
#include "sim/car/finite_check.h"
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

// One whole car-following step (lead control, synthetic driver, pedal, Bullet, sensors,
// comfort, record) behind a constant-speed lead.
void BM_CarFollowingStep(benchmark::State& state) {
  CarFollowingParams p;
  CarFollowingSim sim(p, LeadProfile::constant(p.world.initial_speed_mps), SyntheticDriverParams{});
  for (auto _ : state) benchmark::DoNotOptimize(sim.step().gap_m);
  state.counters["sim_s_per_s"] =
      benchmark::Counter(p.world.dt_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarFollowingStep)->UseRealTime();

// The runner's per-step guard alone (16 finite checks on a step's record and comfort
// measures, sim/car/finite_check.h): its cost as a share of BM_CarFollowingStep.
void BM_StepFiniteCheck(benchmark::State& state) {
  StepRecord r;
  r.lead_position_m = 400.0;
  r.ego_position_m = 360.0;
  r.lead_speed_mps = 25.0;
  r.ego_speed_mps = 24.0;
  r.gap_m = 35.5;
  r.headway_s = 1.48;
  r.pedal_position = 0.31;
  ComfortMeasures c;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(first_non_finite(r, c).has_value());
  }
}
BENCHMARK(BM_StepFiniteCheck);

}  // namespace

BENCHMARK_MAIN();
