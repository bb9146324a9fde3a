// The car-following mode's key table (config/key_table.h): the field lists of
// config/following_fields.h, and between them the rows of the keys read beside the lists
// (choices, lists, files, keys that exclude each other), which are written here and nowhere
// else. Defaults are those of a scenario that sets nothing but its mode.

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "config/following_fields.h"
#include "config/key_table.h"
#include "config/scenario.h"
#include "core/number_text.h"

namespace satsim::config {
namespace {

template <std::size_t N>
std::string numbers_text(const std::array<double, N>& values, const std::string& separator) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : separator) + shortest_number(v);
  return text;
}

}  // namespace

std::vector<KeyRow> following_key_rows() {
  const FollowingScenario s =
      std::get<FollowingScenario>(load_scenario_text("mode = \"car_following\"\n", "<defaults>", ".", {}).spec);
  std::vector<KeyRow> rows{{"simulation.dt_s", "s", "1/" + std::to_string(std::lround(1.0 / s.world.dt_s)),
                            "(0, 0.05]; or `simulation.physics_hz` (integer 20 .. 10^4), not both"}};
  append_rows(rows, "simulation", s.simulation, kSimulationFields);
  append_rows(rows, "road", s.world, kRoadFields);
  rows.push_back({"road.on_collision", "choice", "`\"reset_gap\"`",
                  "`reset_gap` (go on `reset_gap_m` behind the lead) or `end_episode` (a new episode with fresh "
                  "draws)"});
  rows.push_back({"[vehicles.lead]`, `[vehicles.ego]", "table", "mid-size car",
                  "each car's keys below, `vehicles.*` standing for either"});
  append_rows(rows, "vehicles.*", s.vehicles.lead, kVehicleFields);
  rows.push_back({"lead.profile", "choice", "`\"random_braking\"`", "constant, random_braking, sinusoid, stop_and_go, schedule"});
  append_rows(rows, "lead", static_cast<const car::LeadProfileSpec&>(s.lead), kLeadFields);
  rows.push_back({"lead.times_s`, `lead.speeds_mps", "s, m/s lists", "—",
                  "`schedule`: equal lengths, times strictly increasing; piecewise linear"});
  rows.push_back({"lead.trace_file", "path", "—",
                  "`schedule` from a CSV `time_s,speed_mps` (inlined in the effective scenario)"});
  append_rows(rows, "lead.random_braking", s.lead.random_braking, kRandomBrakingFields);
  append_rows(rows, "lead.sinusoid", s.lead.sinusoid, kSinusoidFields);
  append_rows(rows, "lead.stop_and_go", s.lead.stop_and_go, kStopAndGoFields);
  append_rows(rows, "lead.controller", s.lead.controller, kLeadControllerFields);
  rows.push_back({"drivers.trainer", "choice", "`\"synthetic\"`",
                  "`synthetic` (population member 0) or `scripted` (`[drivers.scripted]`)"});
  append_rows(rows, "drivers.synthetic", s.drivers.synthetic.idm, kIdmFields);
  append_rows(rows, "drivers.synthetic", s.drivers.synthetic, kSyntheticDriverFields);
  for (const DrawField& f : kPopulationDrawFields) {
    const car::UniformRange d = s.drivers.population.*f.member;
    rows.push_back({"drivers.population." + std::string(f.key), "`[lo, hi]`",
                    "[" + shortest_number(d.lo) + ", " + shortest_number(d.hi) + "]",
                    range_with_powers(f.range) + ", lo <= hi; each driver draws uniformly from [lo, hi]"});
  }
  append_rows(rows, "drivers.population", s.drivers.population, kPopulationShareFields);
  append_rows(rows, "drivers.distraction", s.drivers.distraction.alert, kHapticAlertFields);
  // The glances' keys are prefixed; the eyes-off median is each driver's draw (above).
  for (const auto& [prefix, glance, first] :
       {std::tuple{"eyes_off", s.drivers.distraction.eyes_off, 1}, {"eyes_on", s.drivers.distraction.eyes_on, 0}}) {
    std::vector<KeyRow> part;
    append_rows(part, "drivers.distraction", glance, kLognormalFields);
    for (std::size_t i = first; i < part.size(); ++i) {
      KeyRow r = part[i];
      r.key.insert(std::string("drivers.distraction.").size(), prefix);
      r.meaning += std::string(" (") + (first ? "eyes-off" : "eyes-on") + " glances of the secondary task, lognormal)";
      rows.push_back(r);
    }
  }
  rows.push_back({"drivers.scripted.trace_file", "path", "—",
                  "pedal trace CSV `time_s,pedal_position[,brake]`; or inline `time_s`, `pedal`, `brake` lists "
                  "(values in [0, 1]); only with `trainer = \"scripted\"`"});
  rows.push_back({"drivers.scripted.speed_mps", "m/s list", "—",
                  "with `time_s`: a speed schedule the scripted driver follows through the powertrain instead of a "
                  "pedal trace; [0, 60]"});
  append_rows(rows, "drivers.scripted", s.drivers.scripted, kScriptedDriverFields);
  append_rows(rows, "drivers.scripted", s.drivers.scripted.tracking_foot, kTrackingFootFields);
  append_rows(rows, "pedal", s.pedal, kPedalFields);
  rows.push_back({"pedal.haptic_forces_N", "N, 3 numbers", "[" + numbers_text(s.pedal.haptic_forces_N, ", ") + "]",
                  "[0, 500] each: none, small, large; the first must be 0"});
  rows.push_back({"learner.algorithm", "choice", "`\"satisficing\"`", "satisficing only"});
  rows.push_back({"learner.alpha", "—", shortest_number(s.learner.params.alpha.constant_alpha),
                  "(0, 1], constant (Section 5.1)"});
  append_rows(rows, "learner", s.learner.params, kFollowingLearnerParamFields);
  append_rows(rows, "learner", s.learner, kDecisionFields);
  rows.push_back({"learner.seed", "integer", std::to_string(s.learner.seed),
                  "[0, 2^62]; > 0: the learner's exploration stream is derived from it instead of the root seed, so "
                  "the same trainer and draws can be trained again with other exploration"});
  rows.push_back({"learner.headway_edges_s", "s, 8 numbers", numbers_text(s.learner.sensors.headway_edges_s, " "),
                  "> 0, strictly increasing: 9 bins"});
  rows.push_back({"learner.inverse_ttc_edges_per_s", "1/s, 8 numbers",
                  numbers_text(s.learner.sensors.inverse_ttc_edges_per_s, " "), "strictly increasing (> 0 closing)"});
  rows.push_back({"phases.run", "choice", "`\"all\"`",
                  "`all`, `train` (no testing), `test` (needs a policy); `--phase` sets it"});
  rows.push_back({"phases.policy", "path", "—",
                  "a saved `pedal.tables` (81 states, 3 actions): tested instead of training; `--policy FILE` sets "
                  "it"});
  append_rows(rows, "phases.train", s.phases.train, kTrainPhaseFields);
  append_rows(rows, "phases.test", s.phases, kTestPhaseFields);
  append_rows(rows, "reward", s.reward.comfort, kComfortFields);
  append_rows(rows, "reward", s.reward, kReinforcerFields);
  append_rows(rows, "output", s.output, kFollowingOutputFields);
  append_rows(rows, "render", s.render, kRenderFields);
  rows.push_back({"render.camera", "choice", "`\"" + s.render.camera + "\"`", "chase, side or top"});
  return rows;
}

}  // namespace satsim::config
