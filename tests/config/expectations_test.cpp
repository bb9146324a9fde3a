// config/expectations.h: the [expectations] table read strictly, and written back.
#include "config/expectations.h"

#include <sstream>

#include <gtest/gtest.h>

#include "config/scenario.h"
#include "core/input_error.h"
#include "tests/support/input_error_of.h"

namespace satsim::config {
namespace {

Expectations read(const std::string& text) {
  const Document doc = parse_document(text, "s.toml");
  Section root = root_section(doc);
  Expectations e = read_expectations(doc, root);
  root.finish();
  return e;
}

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { (void)read(text); });
}

TEST(Expectations, AbsentTableIsEmpty) {
  const Document doc = parse_document("x = 1\n", "s.toml");
  Section root = root_section(doc);
  EXPECT_TRUE(read_expectations(doc, root).empty());
}

TEST(Expectations, QuotedAndDottedKeysNameTheSamePath) {
  const Expectations e = read(
      "[expectations]\n"
      "\"algorithms.satisficing.steady_collisions\" = { min = 0.0, max = 2.0 }\n"
      "algorithms.softmax.steady_path_length = { max = 400 }\n"
      "collisions_haptic = { equals = 0, tolerance = 0.5 }\n"
      "[expectations.hashes]\n"
      "\"curve.csv\" = \"0123456789abcdef\"\n"
      "tables.satisficing = \"fedcba9876543210\"\n");
  ASSERT_EQ(e.bands.size(), 3u);
  EXPECT_EQ(e.bands[0].metric, "algorithms.satisficing.steady_collisions");
  EXPECT_EQ(e.bands[0].describe(), "[0, 2]");
  EXPECT_EQ(e.bands[1].metric, "algorithms.softmax.steady_path_length");
  EXPECT_EQ(e.bands[1].describe(), "<= 400");
  EXPECT_EQ(e.bands[2].metric, "collisions_haptic");
  EXPECT_EQ(e.bands[2].describe(), "= 0 ± 0.5");
  EXPECT_EQ(e.hashes.at("curve.csv"), "0123456789abcdef");
  EXPECT_EQ(e.hashes.at("tables.satisficing"), "fedcba9876543210");
}

TEST(Expectations, BandsAreInclusiveAndRejectNonFinite) {
  MetricBand b;
  b.min = 0.0;
  b.max = 2.0;
  EXPECT_TRUE(b.contains(0.0));
  EXPECT_TRUE(b.contains(2.0));
  EXPECT_FALSE(b.contains(2.0000001));
  EXPECT_FALSE(b.contains(std::nan("")));
  MetricBand eq;
  eq.equals = 1.0;
  eq.tolerance = 0.25;
  EXPECT_TRUE(eq.contains(1.25));
  EXPECT_FALSE(eq.contains(0.7));
}

TEST(Expectations, BadTablesNameFileLineAndKey) {
  EXPECT_EQ(error_of("[expectations]\na = { min = 0, maximum = 1 }\n"),
            "s.toml:2:26: expectations.a.maximum: unknown key");
  EXPECT_EQ(error_of("[expectations]\na = {}\n"), "s.toml:2:5: expectations.a: a band needs min, max or equals");
  EXPECT_EQ(error_of("[expectations]\na = { min = 3, max = 1 }\n"),
            "s.toml:2:22: expectations.a.max: must not be below min (3)");
  EXPECT_EQ(error_of("[expectations]\na = { equals = 1, max = 1 }\n"),
            "s.toml:2:16: expectations.a.equals: give equals or min/max, not both");
  EXPECT_EQ(error_of("[expectations]\na = { max = nan }\n"),
            "s.toml:2:13: expectations.a.max: must be a finite number, got nan");
  EXPECT_EQ(error_of("[expectations]\na = 3\n"),
            "s.toml:2:5: expectations.a: must be a band such as { min = 0, max = 2 } or { equals = 0 }");
  EXPECT_EQ(error_of("[expectations.hashes]\n\"curve.csv\" = \"12\"\n"),
            "s.toml:2:15: expectations.hashes.curve.csv: must be 16 lower-case hex digits (hex64 of fnv1a64), "
            "got '12'");
  EXPECT_EQ(error_of("[expectations]\n\"a b\" = { max = 1 }\n"),
            "s.toml:2:9: expectations.a b: a metric path holds only letters, digits, '_', '-' and '.'");
  EXPECT_EQ(error_of("[expectations]\n\"a\\nb\" = { max = 1 }\n"),
            "s.toml:1:1: expectations: a metric path holds only letters, digits, '_', '-' and '.' (a key holds a "
            "control character)");
  EXPECT_EQ(error_of("[expectations.hashes]\n\"../x\" = \"0123456789abcdef\"\n"),
            "s.toml:2:10: expectations.hashes.../x: must name a file inside the output folder, got '../x'");
}

TEST(Expectations, ToTomlReadsBackTheSame) {
  const std::string text =
      "[expectations]\n"
      "\"algorithms.greedy.steady_path_length\" = { min = 1.5 }\n"
      "worlds = { equals = 10 }\n"
      "[expectations.hashes]\n"
      "\"curve.csv\" = \"0123456789abcdef\"\n";
  const Expectations e = read(text);
  toml::table root;
  root.insert("expectations", expectations_to_toml(e));
  std::ostringstream ss;
  ss << root;
  EXPECT_EQ(read(ss.str()), e);
}

TEST(Expectations, GridScenarioCarriesThemIntoTheEffectiveScenario) {
  const std::string text =
      "mode = \"gridworld\"\n[world]\nmap_text = \"S.G\"\n"
      "[expectations]\n\"algorithms.satisficing.steady_collisions\" = { max = 2 }\n"
      "[expectations.hashes]\n\"curve.csv\" = \"0123456789abcdef\"\n";
  const LoadedScenario first = load_scenario_text(text, "s.toml", ".");
  const auto& grid = std::get<GridScenario>(first.spec);
  ASSERT_EQ(grid.expectations.bands.size(), 1u);
  EXPECT_EQ(*grid.expectations.bands[0].max, 2.0);
  const LoadedScenario again = load_scenario_text(effective_scenario_toml(first.spec), "effective.toml", ".");
  EXPECT_EQ(std::get<GridScenario>(again.spec).expectations, grid.expectations);
}

}  // namespace
}  // namespace satsim::config
