// config/key_table.h: a field list's rows by hand, and scenarios/README.md's key tables as the
// generator writes them (SATSIM_UPDATE_KEY_TABLES=1 rewrites the README's copies).
#include "config/key_table.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace satsim::config {
namespace {

struct Example {
  double rate_hz = 2.5;
  int count = 3;
  bool on = true;
};

inline constexpr std::array kExampleFields{
    number("rate_hz", &Example::rate_hz, open_closed(0.0, 1e9), "Hz", "how often"),
    integer("count", &Example::count, 1, 1000000, "count"),
    flag("on", &Example::on, "whether it runs"),
};

TEST(KeyTable, AFieldListsRowsByHand) {
  std::vector<KeyRow> rows{{"[example]", "table", "—", "a hand row"}};
  append_rows(rows, "example", Example{}, kExampleFields);
  EXPECT_EQ(key_table_markdown(rows),
            "| key | unit / type | default | range / meaning |\n"
            "|---|---|---|---|\n"
            "| `[example]` | table | — | a hand row |\n"
            "| `example.rate_hz` | Hz | 2.5 | (0, 10^9]; how often |\n"
            "| `example.count` | count | 3 | 1 .. 10^6 |\n"
            "| `example.on` | bool | true | whether it runs |\n");
}

TEST(KeyTable, PowersOfTenFromTenThousandOnly) {
  EXPECT_EQ(integer_text(1000), "1000");
  EXPECT_EQ(integer_text(10000), "10^4");
  EXPECT_EQ(integer_text(1048576), "1048576");
  EXPECT_EQ(integer_text(100001), "100001");
  EXPECT_EQ(range_with_powers(closed(-1e9, 0.0)), "[-10^9, 0]");
  EXPECT_EQ(range_with_powers(at_least(0.0)), ">= 0");
}

// The README's copy of a generated table: between a begin line naming it and the end line.
struct Block {
  std::string name;  // "gridworld" or "car-following"
  std::vector<KeyRow> (*rows)();
};

const std::string kEnd = "<!-- end of the generated table -->\n";

std::string begin_line(const Block& b) { return "<!-- generated: the " + b.name + " key table (config/key_table.h) -->\n"; }

class ReadmeTable : public testing::TestWithParam<Block> {};

TEST_P(ReadmeTable, IsTheGeneratedOne) {
  const std::string path = std::string(SATSIM_SOURCE_DIR) + "/scenarios/README.md";
  std::stringstream ss;
  ss << std::ifstream(path).rdbuf();
  const std::string text = ss.str(), begin_text = begin_line(GetParam());
  const std::size_t begin = text.find(begin_text);
  ASSERT_NE(begin, std::string::npos) << path << " has no line " << begin_text;
  const std::size_t from = begin + begin_text.size(), end = text.find(kEnd, from);
  ASSERT_NE(end, std::string::npos) << path << " has no line " << kEnd << " after " << begin_text;
  const std::string generated = key_table_markdown(GetParam().rows());
  const std::string in_readme = text.substr(from, end - from);
  if (in_readme != generated && std::getenv("SATSIM_UPDATE_KEY_TABLES") != nullptr) {
    std::ofstream(path, std::ios::binary) << text.substr(0, from) << generated << text.substr(end);
    GTEST_SKIP() << "rewrote the " << GetParam().name << " table in " << path;
  }
  EXPECT_EQ(in_readme, generated) << "scenarios/README.md's " << GetParam().name
                                  << " key table is not the generated one; rewrite it with "
                                     "SATSIM_UPDATE_KEY_TABLES=1 build/tests/config/config_test "
                                     "--gtest_filter='*ReadmeTable*'";
}

INSTANTIATE_TEST_SUITE_P(KeyTable, ReadmeTable,
                         testing::Values(Block{"gridworld", gridworld_key_rows},
                                         Block{"car-following", following_key_rows}),
                         [](const testing::TestParamInfo<Block>& p) {
                           return p.param.name == "gridworld" ? std::string("gridworld") : std::string("car_following");
                         });

}  // namespace
}  // namespace satsim::config
