// config/number_fields.h and config/following_fields.h: each listed key reads and writes its
// member, checks its range, and scenarios/README.md's rows say the same default, unit and
// range as the list (the README is a user's only view of them).
#include "config/number_fields.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "config/following_fields.h"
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

// The cells of the README table row whose first cell is `key` in backquotes.
std::vector<std::string> row_of(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `" + key + "` |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream cs(line.substr(1));
    for (std::string c; std::getline(cs, c, '|');) cells.push_back(c.substr(1, c.size() - 2));
    return cells;
  }
  return {};
}

template <class S, std::size_t N>
void expect_rows(const std::string& text, const std::string& section, const std::array<NumberField<S>, N>& fields) {
  const S defaults{};
  for (const auto& f : fields) {
    const std::string key = section + "." + std::string(f.key);
    const auto cells = row_of(text, key);
    ASSERT_GE(cells.size(), 4u) << "scenarios/README.md has no row for " << key;
    EXPECT_EQ(cells[1], f.unit) << key;
    EXPECT_EQ(cells[2], shortest_number(defaults.*f.member)) << key;
    EXPECT_EQ(cells[3].substr(0, range_text(f.range).size()), range_text(f.range)) << key;
  }
}

TEST(NumberFields, ReadmeRowsSayTheListsDefaultsUnitsAndRanges) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  expect_rows(text, "road", kRoadFields);
  expect_rows(text, "pedal", kPedalFields);
  // The two vehicles share one row: "`mass_kg` 1600 [100, 50000]; ...".
  const auto cells = row_of(text, "vehicles.lead.*`, `vehicles.ego.*");
  ASSERT_GE(cells.size(), 4u);
  const car::VehicleParams v{};
  for (const auto& f : kVehicleFields)
    EXPECT_NE(cells[3].find("`" + std::string(f.key) + "` " + shortest_number(v.*f.member) + " " + range_text(f.range)),
              std::string::npos)
        << f.key;
}

TEST(NumberFields, RangeTextIsWhatErrorsSay) {
  EXPECT_EQ(range_text(open_closed(0.0, 0.5)), "(0, 0.5]");
  EXPECT_EQ(range_text(closed(0.0, 100000.0)), "[0, 100000]");
  EXPECT_EQ(range_text(above(0.0)), "> 0");
  EXPECT_EQ(range_text(at_least(1.0)), ">= 1");
}

TEST(NumberFields, ReadChecksTheRangeAndWriteGivesItBack) {
  const Document doc = parse_document("[pedal]\ntravel_m = 0.08\ndamping_Nspm = 20\n", "p.toml");
  Section root = root_section(doc);
  auto sec = root.section("pedal");
  car::PedalParams p;
  read_number_fields(*sec, p, kPedalFields);
  EXPECT_EQ(p.travel_m, 0.08);
  EXPECT_EQ(p.damping_Nspm, 20.0);
  EXPECT_EQ(p.moving_mass_kg, car::PedalParams{}.moving_mass_kg);  // absent: kept
  toml::table t;
  write_number_fields(t, p, kPedalFields);
  EXPECT_EQ(t["travel_m"].value<double>(), 0.08);
  EXPECT_EQ(t.size(), kPedalFields.size());

  const Document bad = parse_document("[pedal]\ntravel_m = 0.6\n", "p.toml");
  Section bad_root = root_section(bad);
  auto bad_sec = bad_root.section("pedal");
  EXPECT_EQ(test::input_error_of([&] { read_number_fields(*bad_sec, p, kPedalFields); }),
            "p.toml:2:12: pedal.travel_m: must be (0, 0.5], got 0.6");
}

}  // namespace
}  // namespace satsim::config
