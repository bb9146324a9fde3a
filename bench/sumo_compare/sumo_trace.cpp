// sumo_trace: runs the synthetic driver (delay and noise off) behind a lead that follows
// a recorded speed trace, and prints the trajectory as CSV for compare.py, which runs
// SUMO's IDM on the same lead and reports the differences.
//
// usage: sumo_trace --lead-trace lead.csv [--duration-s 120] [--initial-gap-m 40]
//          [--initial-speed-mps 25] [--every 12] [--a 1] [--b 1.5] [--s0 2] [--T 1.5]
//          [--delta 4] [--v0 33.3]
// Output: time_s,lead_position_m,lead_speed_mps,ego_position_m,ego_speed_mps,gap_m,
//         pedal_position,brake_pedal, one row every `every` steps (12 = 0.1 s) from t = 0.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "sim/car/car_following_sim.h"

namespace {

using namespace satsim::car;

void print_row(double time_s, const RoadWorld& w, double pedal, double brake) {
  const VehicleState lead = w.state(VehicleId::Lead);
  const VehicleState ego = w.state(VehicleId::Ego);
  std::printf("%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", time_s, lead.position_m, lead.speed_mps,
              ego.position_m, ego.speed_mps, w.bumper_gap_m(), pedal, brake);
}

}  // namespace

int main(int argc, char** argv) {
  std::string trace;
  double duration_s = 120.0;
  int every = 12;
  CarFollowingParams params;
  SyntheticDriverParams driver;
  driver.reaction_delay_s = 0.0;
  driver.gap_noise_rel_sd = 0.0;
  driver.closing_speed_noise_sd_mps = 0.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view key = argv[i];
    const char* value = argv[i + 1];
    const double x = std::atof(value);
    if (key == "--lead-trace") trace = value;
    else if (key == "--duration-s") duration_s = x;
    else if (key == "--initial-gap-m") params.world.initial_gap_m = x;
    else if (key == "--initial-speed-mps") params.world.initial_speed_mps = x;
    else if (key == "--every") every = std::max(1, std::atoi(value));
    else if (key == "--a") driver.idm.max_accel_mps2 = x;
    else if (key == "--b") driver.idm.comfort_decel_mps2 = x;
    else if (key == "--s0") driver.idm.min_gap_m = x;
    else if (key == "--T") driver.idm.time_headway_s = x;
    else if (key == "--delta") driver.idm.delta = x;
    else if (key == "--v0") driver.idm.desired_speed_mps = x;
    else {
      std::fprintf(stderr, "sumo_trace: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (trace.empty()) {
    std::fprintf(stderr, "usage: sumo_trace --lead-trace lead.csv [--duration-s s] [--initial-gap-m m] ...\n");
    return 2;
  }
  try {
    CarFollowingSim sim(params, LeadProfile::recorded_trace(trace), driver);
    std::printf("time_s,lead_position_m,lead_speed_mps,ego_position_m,ego_speed_mps,gap_m,pedal_position,brake_pedal\n");
    print_row(0.0, sim.world(), sim.pedal_state().position, 0.0);
    const auto steps = static_cast<long>(duration_s / params.world.dt_s + 0.5);
    for (long k = 1; k <= steps && !sim.ended(); ++k) {
      const StepRecord& r = sim.step();
      if (k % every == 0) print_row(r.time_s, sim.world(), r.pedal_position, r.brake_pedal);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sumo_trace: %s\n", e.what());
    return 2;
  }
  return 0;
}
