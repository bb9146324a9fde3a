// config/fields.h and config/following_fields.h: each listed key reads and writes its
// member, checks its range, and scenarios/README.md's rows say the same default, unit and
// range as the list (the README is a user's only view of them).
#include "config/fields.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <variant>

#include <gtest/gtest.h>

#include "config/following_fields.h"
#include "config/gridworld_fields.h"
#include "config/scenario.h"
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
    if (std::holds_alternative<double S::*>(f.member))
      EXPECT_NE(found->cells[3].find(range_text(f.range)), std::string::npos) << key << ": " << range_text(f.range);
    else if (std::holds_alternative<int S::*>(f.member))
      EXPECT_NE(found->cells[3].find(std::to_string(static_cast<long long>(f.range.min)) + " .. " +
                                     std::to_string(static_cast<long long>(f.range.max))),
                std::string::npos)
          << key;
  }
}

TEST(Fields, ReadmeRowsSayTheListsDefaultsUnitsAndRanges) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  // Both modes have [learner] and [output]: each mode's rows are read from its own part.
  const std::size_t grid_at = text.find("## Gridworld"), following_at = text.find("## Car-following");
  ASSERT_NE(grid_at, std::string::npos);
  ASSERT_NE(following_at, std::string::npos);
  const std::vector<Row> rows = key_rows(text.substr(following_at));
  const std::vector<Row> grid_rows = key_rows(text.substr(grid_at, following_at - grid_at));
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
  const GridScenario g = std::get<GridScenario>(
      load_scenario_text("mode = \"gridworld\"\n[world]\nmap_text = \"SG\"\n", "g.toml", SATSIM_SOURCE_DIR, {}).spec);
  expect_rows(grid_rows, "world", g, kGridWorldFields);
  expect_rows(grid_rows, "world.random", g.random, kRandomWorldFields);
  expect_rows(grid_rows, "world.random", g, kRandomWorldCountFields);
  expect_rows(grid_rows, "world.corridor", grid::CorridorWorldSpec{}, kCorridorWorldFields);
  expect_rows(grid_rows, "rewards", g.rewards, kGridRewardFields);
  expect_rows(grid_rows, "learner", g.learner, kGridLearnerFields);
  expect_rows(grid_rows, "experiment", g.experiment, kGridExperimentFields);
  expect_rows(grid_rows, "output", g, kGridOutputFields);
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
  // The two vehicles share one row: "`mass_kg` 1600 [100, 50000]; ...".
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
