// made_by (runner/output/made_by.h): what summary.json says made a run, {"version", "commit"}
// in that order, the commit null when the build does not know it.

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "runner/output/made_by.h"

namespace satsim::runner {
namespace {

TEST(MadeBy, HoldsTheVersionThenTheCommitAndNothingElse) {
  const nlohmann::ordered_json j = made_by();
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j.begin().key(), "version");
  EXPECT_EQ(std::next(j.begin()).key(), "commit");
  // Ordered: the dump starts with the version, so two builds' summaries compare line by line.
  EXPECT_EQ(j.dump().rfind("{\"version\":\"", 0), 0u) << j.dump();
}

TEST(MadeBy, TheVersionIsTheProjectsThreeNumberVersion) {
  const nlohmann::ordered_json j = made_by();
  ASSERT_TRUE(j["version"].is_string());
  // project(satsim VERSION x.y.z) in the top CMakeLists.txt.
  EXPECT_TRUE(std::regex_match(j["version"].get<std::string>(), std::regex(R"(\d+\.\d+\.\d+)"))) << j["version"];
  EXPECT_EQ(j["version"], std::string(kVersion));
}

TEST(MadeBy, TheCommitIsTwelveHexDigitsOrNullWhenUnknown) {
  const nlohmann::ordered_json j = made_by();
  if (std::string(kGitCommit).empty()) {
    // Not configured in a git checkout: null, never an empty string.
    EXPECT_TRUE(j["commit"].is_null()) << j.dump();
    return;
  }
  // 12 hex digits, "+dirty" when the work tree had changes at configure time (core/version.h.in).
  ASSERT_TRUE(j["commit"].is_string()) << j.dump();
  EXPECT_TRUE(std::regex_match(j["commit"].get<std::string>(), std::regex("[0-9a-f]{12}(\\+dirty)?"))) << j["commit"];
  EXPECT_EQ(j["commit"], std::string(kGitCommit));
}

}  // namespace
}  // namespace satsim::runner
