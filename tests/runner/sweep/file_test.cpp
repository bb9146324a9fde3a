// Sweep files: the format of docs/SWEEPS.md, read strictly, errors located in the file.

#include <gtest/gtest.h>

#include "runner/sweep/file.h"
#include "tests/support/input_error_of.h"

namespace satsim::runner {
namespace {

const std::string kDir = std::string(SATSIM_SOURCE_DIR) + "/scenarios/sweeps";
const std::string kBase = "base = \"../paper/section4_3.toml\"\n";

SweepSpec parse(const std::string& text) { return read_sweep_text(text, "s.toml", kDir); }

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { parse(text); });
}

std::vector<std::string> texts(const SweepAxis& a) {
  std::vector<std::string> out;
  for (const auto& v : a.values) out.push_back(v.text);
  return out;
}

TEST(SweepFile, ReadsTheTinySweepInFileOrder) {
  const SweepSpec s = read_sweep_file(kDir + "/tiny.toml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.seeds, 2);
  EXPECT_EQ(s.base, std::filesystem::path(SATSIM_SOURCE_DIR "/scenarios/paper/section4_3.toml").lexically_normal());
  ASSERT_EQ(s.settings.size(), 9u);
  EXPECT_EQ(s.settings.front().key, "world.random.width");  // file order, not toml++'s sorted order
  EXPECT_EQ(s.settings.back().key, "output.pictures");
  EXPECT_EQ(s.settings.back().value.text, "false");
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.axes[0].key, "world.rc");
  EXPECT_EQ(texts(s.axes[0]), (std::vector<std::string>{"0.6", "0.99"}));
  EXPECT_EQ(s.axes[1].key, "world.random.obstacles");
  EXPECT_EQ(texts(s.axes[1]), (std::vector<std::string>{"2", "6"}));
  EXPECT_EQ(texts(s.axes[2]), (std::vector<std::string>{"[\"satisficing\"]", "[\"softmax\"]"}));
  EXPECT_EQ(s.paired, std::vector<std::string>{"learner.algorithms"});  // the algorithm axis by default
}

TEST(SweepFile, RangesListsAndNestedKeys) {
  const SweepSpec s = parse(kBase +
                            "[axes]\n"
                            "world.rc = { from = 0.5, to = 0.9, step = 0.1 }\n"
                            "\"world.random.obstacles\" = { from = 5, to = 65, step = 20 }\n"
                            "learner.gamma = [0.95, 1, 0.995]\n");
  ASSERT_EQ(s.axes.size(), 3u);
  // 0.5 + 4 * 0.1 is 0.9000000000000001: rounded to 12 digits; integers stay integers.
  EXPECT_EQ(texts(s.axes[0]), (std::vector<std::string>{"0.5", "0.6", "0.7", "0.8", "0.9"}));
  EXPECT_EQ(texts(s.axes[1]), (std::vector<std::string>{"5", "25", "45", "65"}));
  EXPECT_EQ(texts(s.axes[2]), (std::vector<std::string>{"0.95", "1", "0.995"}));
  EXPECT_EQ(s.axes[0].where.line, 3);
  EXPECT_EQ(s.axes[2].values[1].where.column, 24);
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.seeds, 1);
  EXPECT_TRUE(s.paired.empty());
}

TEST(SweepFile, InlineTablesAreValuesWrittenWithSortedKeys) {
  // A whole sub-table as one axis value (the corridor family's members): its TOML text,
  // keys sorted, nested tables and arrays included, so an override replaces the table.
  const SweepSpec s = read_sweep_text(
      kBase + "[axes]\nworld = [{ corridor = {} }, { corridor = { jag_cells = 0, corridor_positions = [2, 15] } }]\n",
      "s.toml", kDir);
  ASSERT_EQ(s.axes.size(), 1u);
  ASSERT_EQ(s.axes[0].values.size(), 2u);
  EXPECT_EQ(s.axes[0].values[0].text, "{ \"corridor\" = {} }");
  EXPECT_EQ(s.axes[0].values[1].text, "{ \"corridor\" = { \"corridor_positions\" = [2, 15], \"jag_cells\" = 0 } }");
}

TEST(SweepFile, ErrorsAreOneLineAndLocated) {
  EXPECT_EQ(error_of(kBase + "seed = 3\n[axes]\nworld.rc = [0.6]\n"),
            "s.toml:2:8: seed: unknown key (a sweep file has base, name, seeds, paired, [set], [axes])");
  EXPECT_EQ(error_of(kBase + "[axes]\n\"learner.gamma\" = []\n"),
            "s.toml:3:19: learner.gamma: an axis needs at least one value");
  EXPECT_EQ(error_of(kBase + "[axes]\nworld.rc = [0.6, 0.6]\n"), "s.toml:3:18: world.rc: value 0.6 appears twice");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = { from = 5, to = 1, step = 1 }\n"), "s.toml:3:22: n.to: must be >= from");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = { from = 5, to = 10, step = 0 }\n"), "s.toml:3:33: n.step: must be > 0");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = { from = 5, to = 10 }\n"),
            "s.toml:3:5: n: a range needs from, to and step; 'step' is missing");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = { from = 5, to = 10, step = 1, by = 2 }\n"),
            "s.toml:3:41: n.by: unknown key in a range (expected from, to, step)");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = 5\n"),
            "s.toml:3:5: n: an axis is a list of values or a range { from, to, step }, got an integer");
  EXPECT_EQ(error_of(kBase + "[axes]\n"), "s.toml:2:1: axes: nothing to sweep: give at least one axis or seeds > 1");
  EXPECT_EQ(error_of(kBase + "seeds = 0\n"), "s.toml:2:9: seeds: must be in [1, 1000000], got 0");
  EXPECT_EQ(error_of(kBase + "paired = [\"world.rc\"]\n[axes]\nn = [1]\n"), "s.toml:2:11: paired: 'world.rc' is not an axis");
  EXPECT_EQ(error_of(kBase + "[set]\nn = 1\n[axes]\nn = [1]\n"), "s.toml:5:5: n: is both in [set] and in [axes]");
  EXPECT_EQ(error_of("base = \"nope.toml\"\nseeds = 2\n"), "s.toml:1:8: base: no such file: " + kDir + "/nope.toml");
  EXPECT_EQ(error_of("seeds = 2\n"), "s.toml:1:1: base: is required (the base scenario file)");
  // A name longer than a file name may be (255 bytes here) is an input error, not a crash.
  const std::string long_name(300, 'x');
  EXPECT_EQ(error_of("base = \"" + long_name + "\"\nseeds = 2\n"),
            "s.toml:1:8: base: File name too long: " + kDir + "/" + long_name);
  EXPECT_EQ(error_of("base = \".\"\nseeds = 2\n"), "s.toml:1:8: base: no such file: " + kDir + "/");
  // Type names are the scenario reader's (config::type_name), dates included.
  EXPECT_EQ(error_of(kBase + "[axes]\nn = [1979-05-27]\n"),
            "s.toml:3:6: n: a value must be a string, number, boolean, array or inline table, got a date");
  EXPECT_EQ(error_of(kBase + "[axes]\nn = { from = 5, to = 10, step = \"x\" }\n"),
            "s.toml:3:33: n.step: must be a finite number, got a string");
  EXPECT_EQ(error_of(kBase + "[axes\n"), "s.toml:2:6: Error while parsing table header: expected ']', saw '\\n'");
}

}  // namespace
}  // namespace satsim::runner
