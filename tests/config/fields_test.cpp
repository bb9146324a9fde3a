// config/fields.h and the field lists: each listed key reads and writes its member and checks
// its range, and every end of a range loads. scenarios/README.md's key tables are generated
// from the same lists (tests/config/key_table_test.cpp).
#include "config/fields.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "config/following_fields.h"
#include "config/gridworld_fields.h"
#include "config/scenario.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

// The finite ends of a field's range, an open end moved inside by a millionth (of the
// value, or absolutely at 0), as text for an override.
template <class S>
std::vector<std::string> range_ends(const Field<S>& f) {
  std::vector<std::string> ends;
  if (std::holds_alternative<bool S::*>(f.member)) return ends;
  const bool integer = std::holds_alternative<int S::*>(f.member);
  const auto inside = [](double v, double toward) { return v + (toward > v ? 1 : -1) * 1e-6 * std::max(1.0, std::abs(v)); };
  const Range& r = f.range;
  const auto text = [&](double v) {
    return integer ? std::to_string(static_cast<long long>(v)) : shortest_number(v);
  };
  if (r.min > -1e299) ends.push_back(text(r.min_open ? inside(r.min, r.max) : r.min));
  if (r.max < 1e299) ends.push_back(text(r.max_open ? inside(r.max, r.min) : r.max));
  return ends;
}

// Each field of `fields` under `section` set in turn to each end of its range, on the
// scenario `base`; returns "key = value: error" for each that does not load.
template <class S, std::size_t N>
std::vector<std::string> refused_ends(const std::string& base, const std::string& section,
                                      const std::array<Field<S>, N>& fields) {
  std::vector<std::string> refused;
  for (const Field<S>& f : fields)
    for (const std::string& v : range_ends(f)) {
      const std::string key = section + "." + std::string(f.key);
      try {
        load_scenario_text(base, "f.toml", SATSIM_SOURCE_DIR "/scenarios", {{key, v}});
      } catch (const InputError& e) {
        refused.push_back(key + " = " + v + ": " + e.what());
      }
    }
  return refused;
}

// What a field's range admits, the model takes: the range is what users read (the README,
// the loader's messages), so a model's own check behind it with a narrower range would
// refuse a documented value with a second, different message (as it did for
// vehicles.*.mass_kg above 40 000 kg, random_braking.decel_max_mps2 and
// stop_and_go.decel_mps2 above 10, stop_and_go.cruise_s = 0, vehicles.*.length_m below the
// 2.8 m wheelbase and the gridworld's tremble_decay = 0). Each field in turn at each finite
// end of its range loads, on the default scenario of its mode, unless a rule that ties it
// to another key or to a resource limit refuses it: exactly those listed below.
TEST(Fields, EveryEndOfAFieldsRangeLoads) {
  const std::string following = "mode = \"car_following\"\n";
  // The scripted trainer's keys are read only with it (a speed schedule: no trace file).
  const std::string scripted = following + "[drivers]\ntrainer = \"scripted\"\n[drivers.scripted]\n"
                                           "time_s = [0, 10]\nspeed_mps = [20, 20]\n";
  std::vector<std::string> refused;
  const auto add = [&](std::vector<std::string> more) { refused.insert(refused.end(), more.begin(), more.end()); };
  add(refused_ends(following, "simulation", kSimulationFields));
  add(refused_ends(following, "road", kRoadFields));
  add(refused_ends(following, "vehicles.lead", kVehicleFields));
  add(refused_ends(following, "vehicles.ego", kVehicleFields));
  add(refused_ends(following, "lead", kLeadFields));
  add(refused_ends(following, "lead.random_braking", kRandomBrakingFields));
  add(refused_ends(following, "lead.sinusoid", kSinusoidFields));
  add(refused_ends(following, "lead.stop_and_go", kStopAndGoFields));
  add(refused_ends(following, "lead.controller", kLeadControllerFields));
  add(refused_ends(following, "drivers.synthetic", kIdmFields));
  add(refused_ends(following, "drivers.synthetic", kSyntheticDriverFields));
  add(refused_ends(following, "drivers.population", kPopulationShareFields));
  add(refused_ends(following, "drivers.distraction", kHapticAlertFields));
  add(refused_ends(scripted, "drivers.scripted", kScriptedDriverFields));
  add(refused_ends(scripted, "drivers.scripted", kTrackingFootFields));
  add(refused_ends(following, "pedal", kPedalFields));
  add(refused_ends(following, "learner", kFollowingLearnerParamFields));
  add(refused_ends(following, "learner", kDecisionFields));
  add(refused_ends(following, "phases.train", kTrainPhaseFields));
  add(refused_ends(following, "phases.test", kTestPhaseFields));
  add(refused_ends(following, "reward", kComfortFields));
  add(refused_ends(following, "reward", kReinforcerFields));
  add(refused_ends(following, "output", kFollowingOutputFields));
  add(refused_ends(following, "render", kRenderFields));
  const std::string map = "mode = \"gridworld\"\n[world]\nmap_text = \"SG\"\n";
  const std::string random = "mode = \"gridworld\"\n[world.random]\n";
  const std::string corridor = "mode = \"gridworld\"\n[world.corridor]\n";
  add(refused_ends(map, "world", kGridWorldFields));
  add(refused_ends(random, "world.random", kRandomWorldFields));
  add(refused_ends(random, "world.random", kRandomWorldCountFields));
  add(refused_ends(corridor, "world.corridor", kCorridorWorldFields));
  add(refused_ends(map, "rewards", kGridRewardFields));
  add(refused_ends(map, "learner", kGridLearnerFields));
  add(refused_ends(map, "experiment", kGridExperimentFields));
  add(refused_ends(map, "output", kGridOutputFields));
  const std::vector<std::string> expected = {
      // 4 x horizon / interval speed knots, at most 10^7 (scenarios/README.md, "Resource limits")
      "lead.random_braking.interval_min_s = 1e-06",
      // each max at least its min (defaults 15 s, 1 m/s^2, 1 s)
      "lead.random_braking.interval_max_s = 1e-06",
      "lead.random_braking.decel_max_mps2 = 1e-06",
      "lead.random_braking.duration_max_s = 1e-06",
      // the events must cover the longest segment (900 s)
      "lead.random_braking.horizon_s = 1e-06",
      // amplitude at most the mean speed (default amplitude 3 m/s)
      "lead.sinusoid.mean_speed_mps = 0",
      "lead.sinusoid.amplitude_mps = 60",
      // low at most high (default high 15 m/s)
      "lead.stop_and_go.low_speed_mps = 60",
      // give_way_share + resist_share at most 1 (defaults sum to more than 0)
      "drivers.population.give_way_share = 1",
      "drivers.population.resist_share = 1",
      // max_hold_s (default 3 s) 0 or at least both holds
      "learner.train_hold_s = 60",
      "learner.test_hold_s = 60",
      // pictures fit worlds up to 1008 x 1016 cells
      "world.random.width = 1024",
      "world.random.height = 1024",
      // the start and the goal stay free: at most 16 x 16 - 2 obstacles
      "world.random.obstacles = 1048576",
      // the memory of the test traces (scenarios/README.md, "Resource limits")
      "world.random.worlds = 100000",
      // the wall must leave the first and last columns open; corridors lie within the world
      "world.corridor.size_cells = 4",
      "world.corridor.size_cells = 1024",  // and pictures fit worlds up to 1008 x 1016 cells
      "world.corridor.corridor_length_cells = 1024",
      "world.corridor.corridor_width_cells = 1024",
      "world.corridor.jag_cells = 512",
      // the memory of the test traces
      "experiment.learners = 1000000",
      // test_every at most epochs (default 20 000)
      "experiment.epochs = 1",
      "experiment.test_every = 100000000",
  };
  std::vector<std::string> refused_keys;
  for (const std::string& r : refused) refused_keys.push_back(r.substr(0, r.find(": ")));
  for (const std::string& r : refused)
    EXPECT_NE(std::find(expected.begin(), expected.end(), r.substr(0, r.find(": "))), expected.end())
        << "refused with no rule that ties it to another key: " << r;
  for (const std::string& e : expected)
    EXPECT_NE(std::find(refused_keys.begin(), refused_keys.end(), e), refused_keys.end())
        << "loads, though listed as refused: " << e;
}

TEST(Fields, RangeTextIsWhatErrorsSay) {
  EXPECT_EQ(range_text(open_closed(0.0, 0.5)), "(0, 0.5]");
  EXPECT_EQ(range_text(closed(0.0, 100000.0)), "[0, 100000]");
  EXPECT_EQ(range_text(above(0.0)), "> 0");
  EXPECT_EQ(range_text(at_least(1.0)), ">= 1");
}

TEST(Fields, ReadChecksTheRangeAndWriteGivesItBack) {
  const Document doc = parse_document("[pedal]\ntravel_m = 0.08\ndamping_Nspm = 20\n", "p.toml");
  Section root = root_section(doc);
  auto sec = root.section("pedal");
  car::PedalParams p;
  read_fields(*sec, p, kPedalFields);
  EXPECT_EQ(p.travel_m, 0.08);
  EXPECT_EQ(p.damping_Nspm, 20.0);
  EXPECT_EQ(p.moving_mass_kg, car::PedalParams{}.moving_mass_kg);  // absent: kept
  toml::table t;
  write_fields(t, p, kPedalFields);
  EXPECT_EQ(t["travel_m"].value<double>(), 0.08);
  EXPECT_EQ(t.size(), kPedalFields.size());

  const Document bad = parse_document("[pedal]\ntravel_m = 0.6\n", "p.toml");
  Section bad_root = root_section(bad);
  auto bad_sec = bad_root.section("pedal");
  EXPECT_EQ(test::input_error_of([&] { read_fields(*bad_sec, p, kPedalFields); }),
            "p.toml:2:12: pedal.travel_m: must be in (0, 0.5], got 0.6");
}

}  // namespace
}  // namespace satsim::config
