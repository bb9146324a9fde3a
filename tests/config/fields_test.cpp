// config/fields.h and config/following_fields.h: each listed key reads and writes its
// member, checks its range, and scenarios/README.md's car-following rows say the same default,
// unit and range as the list (the README is a user's only view of them; the gridworld table
// is generated, tests/config/key_table_test.cpp).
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

std::string readme() {
  std::ifstream in(std::string(SATSIM_SOURCE_DIR) + "/scenarios/README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A row of a README key table: the full keys its first cell names ("`learner.tremble_H`,
// `.tremble_decay`" names learner.tremble_H and learner.tremble_decay) and its cells.
struct Row {
  std::vector<std::string> keys;
  std::vector<std::string> cells;
};

// "10^6" as the loader's messages write it, "1000000".
std::string powers_written_out(std::string cell) {
  for (std::size_t at = cell.find("10^"); at != std::string::npos; at = cell.find("10^", at)) {
    std::size_t end = at + 3;
    while (end < cell.size() && std::isdigit(static_cast<unsigned char>(cell[end]))) ++end;
    if (end == at + 3) {
      at = end;
      continue;
    }
    cell.replace(at, end - at, "1" + std::string(std::stoul(cell.substr(at + 3, end - at - 3)), '0'));
  }
  return cell;
}

std::vector<Row> key_rows(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    Row row;
    std::istringstream cs(line.substr(1));
    for (std::string c; std::getline(cs, c, '|');) row.cells.push_back(powers_written_out(c.substr(1, c.size() - 2)));
    const std::string& first = row.cells[0];
    for (std::size_t a = first.find('`'); a != std::string::npos; a = first.find('`', first.find('`', a + 1) + 1)) {
      std::string key = first.substr(a + 1, first.find('`', a + 1) - a - 1);
      if (key.rfind('.', 0) == 0 && !row.keys.empty())
        key = row.keys.front().substr(0, row.keys.front().rfind('.')) + key;
      row.keys.push_back(key);
    }
    rows.push_back(row);
  }
  return rows;
}

// Part i of a cell listing one value per key ("0.001, 0.999"), or the whole cell when it
// holds one value for all of them.
std::string part(const std::string& cell, std::size_t i, std::size_t keys) {
  std::vector<std::string> parts;
  for (std::size_t a = 0, b; a <= cell.size(); a = b + 2) {
    b = cell.find(", ", a);
    if (b == std::string::npos) b = cell.size();
    parts.push_back(cell.substr(a, b - a));
  }
  return parts.size() == keys ? parts[i] : cell;
}

template <class S>
std::string default_text(const S& s, const Field<S>& f) {
  return std::visit(
      [&](auto m) {
        const auto v = s.*m;
        if constexpr (std::is_same_v<decltype(v), const bool>) return std::string(v ? "true" : "false");
        else if constexpr (std::is_same_v<decltype(v), const int>) return std::to_string(v);
        else return shortest_number(v);
      },
      f.member);
}

// Every field of `fields` has a row of `rows` under `section` saying its default (from
// `defaults`, the loaded scenario's), unit and range: a row of its own or shared with its
// neighbours ("`a.x`, `.y` | s | 1, 2 | ..."), or a "`section.*`" row naming "`x` default".
template <class S, std::size_t N>
void expect_rows(const std::vector<Row>& rows, const std::string& section, const S& defaults,
                 const std::array<Field<S>, N>& fields) {
  for (const Field<S>& f : fields) {
    const std::string key = section + "." + std::string(f.key);
    const std::string value = default_text(defaults, f);
    const Row* found = nullptr;
    std::size_t i = 0;
    for (const Row& r : rows)
      for (std::size_t k = 0; k < r.keys.size(); ++k)
        if (r.keys[k] == key) found = &r, i = k;
    if (found == nullptr) {
      for (const Row& r : rows)
        if (!r.keys.empty() && r.keys[0] == section + ".*") found = &r;
      ASSERT_NE(found, nullptr) << "scenarios/README.md has no row for " << key;
      EXPECT_NE(found->cells[3].find("`" + std::string(f.key) + "` " + value), std::string::npos) << key;
      continue;
    }
    ASSERT_GE(found->cells.size(), 4u) << key;
    const std::size_t n = found->keys.size();
    EXPECT_EQ(part(found->cells[1], i, n), f.unit.empty() ? "—" : f.unit) << key;
    EXPECT_EQ(part(found->cells[2], i, n), value) << key;
    if (std::holds_alternative<double S::*>(f.member)) {
      EXPECT_NE(found->cells[3].find(range_text(f.range)), std::string::npos) << key << ": " << range_text(f.range);
    } else if (std::holds_alternative<int S::*>(f.member)) {
      EXPECT_NE(found->cells[3].find(std::to_string(static_cast<long long>(f.range.min)) + " .. " +
                                     std::to_string(static_cast<long long>(f.range.max))),
                std::string::npos)
          << key;
    }
  }
}

TEST(Fields, ReadmeRowsSayTheListsDefaultsUnitsAndRanges) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  // Both modes have [learner] and [output]: the car-following rows are read from its own part.
  const std::size_t following_at = text.find("## Car-following");
  ASSERT_NE(following_at, std::string::npos);
  const std::vector<Row> rows = key_rows(text.substr(following_at));
  const FollowingScenario s = std::get<FollowingScenario>(
      load_scenario_text("mode = \"car_following\"\n", "f.toml", SATSIM_SOURCE_DIR "/scenarios", {}).spec);
  expect_rows(rows, "simulation", s.simulation, kSimulationFields);
  expect_rows(rows, "road", s.world, kRoadFields);
  expect_rows(rows, "lead", static_cast<const car::LeadProfileSpec&>(s.lead), kLeadFields);
  expect_rows(rows, "lead.random_braking", s.lead.random_braking, kRandomBrakingFields);
  expect_rows(rows, "lead.sinusoid", s.lead.sinusoid, kSinusoidFields);
  expect_rows(rows, "lead.stop_and_go", s.lead.stop_and_go, kStopAndGoFields);
  expect_rows(rows, "lead.controller", s.lead.controller, kLeadControllerFields);
  expect_rows(rows, "drivers.synthetic", s.drivers.synthetic.idm, kIdmFields);
  expect_rows(rows, "drivers.synthetic", s.drivers.synthetic, kSyntheticDriverFields);
  expect_rows(rows, "drivers.population", s.drivers.population, kPopulationShareFields);
  expect_rows(rows, "drivers.distraction", s.drivers.distraction.alert, kHapticAlertFields);
  expect_rows(rows, "drivers.scripted", s.drivers.scripted, kScriptedDriverFields);
  expect_rows(rows, "drivers.scripted", s.drivers.scripted.tracking_foot, kTrackingFootFields);
  expect_rows(rows, "pedal", s.pedal, kPedalFields);
  expect_rows(rows, "learner", s.learner.params, kFollowingLearnerParamFields);
  expect_rows(rows, "learner", s.learner, kDecisionFields);
  expect_rows(rows, "phases.train", s.phases.train, kTrainPhaseFields);
  expect_rows(rows, "phases.test", s.phases, kTestPhaseFields);
  expect_rows(rows, "reward", s.reward.comfort, kComfortFields);
  expect_rows(rows, "reward", s.reward, kReinforcerFields);
  expect_rows(rows, "output", s.output, kFollowingOutputFields);
  expect_rows(rows, "render", s.render, kRenderFields);
  // The gridworld table is generated from its lists (tests/config/key_table_test.cpp).
  // The population's draws: "`key` [lo, hi]" in its `.*` row.
  const Row* draws = nullptr;
  for (const Row& r : rows)
    if (!r.keys.empty() && r.keys[0] == "drivers.population.*") draws = &r;
  ASSERT_NE(draws, nullptr);
  for (const DrawField& f : kPopulationDrawFields) {
    const car::UniformRange d = s.drivers.population.*f.member;
    EXPECT_NE(draws->cells[3].find("`" + std::string(f.key) + "` [" + shortest_number(d.lo) + ", " +
                                   shortest_number(d.hi) + "]"),
              std::string::npos)
        << f.key;
  }
  // The glance distributions' keys are "<prefix><key>" (config/following_fields.h).
  const Row* glances = nullptr;
  for (const Row& r : rows)
    if (!r.keys.empty() && r.keys[0] == "drivers.distraction.*") glances = &r;
  ASSERT_NE(glances, nullptr);
  for (const auto& [prefix, d, first] : {std::tuple{"eyes_off", s.drivers.distraction.eyes_off, 1}, {"eyes_on", s.drivers.distraction.eyes_on, 0}})
    for (std::size_t i = first; i < kLognormalFields.size(); ++i)
      EXPECT_NE(glances->cells[3].find("`" + std::string(prefix) + std::string(kLognormalFields[i].key) + "` " +
                                       default_text(d, kLognormalFields[i])),
                std::string::npos)
          << prefix << kLognormalFields[i].key;
  // The two vehicles share one row: "`mass_kg` 1600 [100, 40000]; ...".
  const Row* vehicles = nullptr;
  for (const Row& r : rows)
    if (!r.keys.empty() && r.keys[0] == "vehicles.lead.*") vehicles = &r;
  ASSERT_NE(vehicles, nullptr);
  for (const auto& f : kVehicleFields)
    EXPECT_NE(vehicles->cells[3].find("`" + std::string(f.key) + "` " + default_text(s.vehicles.lead, f) + " " +
                                      range_text(f.range)),
              std::string::npos)
        << f.key;
}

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
      // max_hold_s (default 30 s) 0 or at least both holds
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
            "p.toml:2:12: pedal.travel_m: must be (0, 0.5], got 0.6");
}

}  // namespace
}  // namespace satsim::config
