#include "sim/car/population.h"

#include <cstdio>
#include <stdexcept>

namespace satsim::car {

namespace {

double draw(const UniformRange& r, Rng& rng) { return r.lo == r.hi ? r.lo : rng.uniform(r.lo, r.hi); }

const char* mode_name(FootMode m) {
  return m == FootMode::GiveWay ? "give_way" : m == FootMode::Resist ? "resist" : "relax";
}

}  // namespace

std::vector<DriverProfile> draw_population(const PopulationParams& params, std::uint64_t root_seed,
                                           const SyntheticDriverParams& base,
                                           const DistractionParams& distraction) {
  check_population_params(params);
  std::vector<DriverProfile> drivers;
  drivers.reserve(static_cast<std::size_t>(params.count));
  for (int i = 0; i < params.count; ++i) {
    DriverProfile d;
    d.index = i;
    d.seed = derive_named_seed(root_seed, "driver", static_cast<std::uint64_t>(i));
    Rng rng(derive_named_seed(d.seed, "population"));
    d.driver = base;
    d.driver.idm.max_accel_mps2 = draw(params.max_accel_mps2, rng);
    d.driver.idm.comfort_decel_mps2 = draw(params.comfort_decel_mps2, rng);
    d.driver.idm.min_gap_m = draw(params.min_gap_m, rng);
    d.driver.idm.time_headway_s = draw(params.time_headway_s, rng);
    d.driver.idm.desired_speed_mps = draw(params.desired_speed_mps, rng);
    d.driver.reaction_delay_s = draw(params.reaction_delay_s, rng);
    d.driver.gap_noise_rel_sd = draw(params.gap_noise_rel_sd, rng);
    d.driver.closing_speed_noise_sd_mps = draw(params.closing_speed_noise_sd_mps, rng);
    d.driver.foot_transfer_s = draw(params.foot_transfer_s, rng);
    const double u = rng.uniform01();
    d.driver.foot.mode = u < params.give_way_share ? FootMode::GiveWay
                         : u < params.give_way_share + params.resist_share ? FootMode::Resist
                                                                            : FootMode::Relax;
    d.distraction = distraction;
    d.distraction.eyes_off.median_s = draw(params.eyes_off_median_s, rng);
    drivers.push_back(d);
  }
  return drivers;
}

std::string population_csv(const std::vector<DriverProfile>& drivers) {
  std::string out =
      "index,seed,max_accel_mps2,comfort_decel_mps2,min_gap_m,time_headway_s,desired_speed_mps,delta,"
      "reaction_delay_s,gap_noise_rel_sd,closing_speed_noise_sd_mps,foot_transfer_s,foot_mode,"
      "eyes_off_median_s\n";
  char row[512];
  for (const DriverProfile& d : drivers) {
    const SyntheticDriverParams& p = d.driver;
    const int n = std::snprintf(row, sizeof row, "%d,%llu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g\n",
                                d.index, static_cast<unsigned long long>(d.seed), p.idm.max_accel_mps2,
                                p.idm.comfort_decel_mps2, p.idm.min_gap_m, p.idm.time_headway_s,
                                p.idm.desired_speed_mps, p.idm.delta, p.reaction_delay_s, p.gap_noise_rel_sd,
                                p.closing_speed_noise_sd_mps, p.foot_transfer_s, mode_name(p.foot.mode),
                                d.distraction.eyes_off.median_s);
    out.append(row, static_cast<std::size_t>(n));
  }
  return out;
}

void check_population_params(const PopulationParams& p) {
  auto range = [](const UniformRange& r, const char* field) {
    if (!(r.lo <= r.hi)) throw std::invalid_argument(std::string("population.") + field + ": lo > hi");
  };
  if (p.count < 0) throw std::invalid_argument("population.count is negative");
  range(p.max_accel_mps2, "max_accel_mps2");
  range(p.comfort_decel_mps2, "comfort_decel_mps2");
  range(p.min_gap_m, "min_gap_m");
  range(p.time_headway_s, "time_headway_s");
  range(p.desired_speed_mps, "desired_speed_mps");
  range(p.reaction_delay_s, "reaction_delay_s");
  range(p.gap_noise_rel_sd, "gap_noise_rel_sd");
  range(p.closing_speed_noise_sd_mps, "closing_speed_noise_sd_mps");
  range(p.foot_transfer_s, "foot_transfer_s");
  range(p.eyes_off_median_s, "eyes_off_median_s");
  if (!(p.give_way_share >= 0.0 && p.resist_share >= 0.0 && p.give_way_share + p.resist_share <= 1.0)) {
    throw std::invalid_argument("population: foot-mode shares must be >= 0 and sum to <= 1");
  }
}

}  // namespace satsim::car
