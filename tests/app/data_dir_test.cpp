// Where the tool finds its scenarios (app/data_dir.h), in process: the flag, then
// $SATSIM_DATA_DIR, then $SATSIM_SCENARIO_DIR, then beside the executable, then the current
// folder; each refusal names what was given or where it looked.

#include "app/data_dir.h"

#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::app {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_data_dir");

// Each test starts with neither variable set and in a folder of its own, and leaves the
// process as it found it.
class DataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"SATSIM_DATA_DIR", "SATSIM_SCENARIO_DIR"}) {
      if (const char* v = std::getenv(name)) saved_.emplace_back(name, v);
      ::unsetenv(name);
    }
    cwd_ = fs::current_path();
    here_ = kRoot.fresh(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(here_);
    fs::current_path(here_);
  }
  void TearDown() override {
    fs::current_path(cwd_);
    ::unsetenv("SATSIM_DATA_DIR");
    ::unsetenv("SATSIM_SCENARIO_DIR");
    for (const auto& [name, v] : saved_) ::setenv(name.c_str(), v.c_str(), 1);
  }
  // A folder holding scenarios/ (and scenarios/sweeps/, which the current-folder rule looks for).
  fs::path data(const std::string& name) const {
    fs::create_directories(here_ / name / "scenarios" / "sweeps");
    return here_ / name;
  }
  fs::path here_, cwd_;
  std::vector<std::pair<std::string, std::string>> saved_;
};

std::string error_of(const std::string& flag) { return test::input_error_of([&] { scenario_data_dir(flag); }); }

TEST_F(DataDir, TheFlagNamesAFolderHoldingScenarios) {
  EXPECT_EQ(scenario_data_dir(data("a").string()), here_ / "a" / "scenarios");
  fs::create_directories(here_ / "empty");
  EXPECT_EQ(error_of((here_ / "empty").string()),
            "<command line>: --data-dir: " + (here_ / "empty").string() + " holds no scenarios/ folder");
  EXPECT_EQ(error_of((here_ / "missing").string()),
            "<command line>: --data-dir: " + (here_ / "missing").string() + " holds no scenarios/ folder");
}

TEST_F(DataDir, TheFlagComesBeforeTheVariables) {
  ::setenv("SATSIM_DATA_DIR", (here_ / "missing").c_str(), 1);  // would be refused if looked at
  EXPECT_EQ(scenario_data_dir(data("a").string()), here_ / "a" / "scenarios");
}

TEST_F(DataDir, SatsimDataDirIsTheSameAsTheFlagAndRefusedByItsName) {
  ::setenv("SATSIM_DATA_DIR", data("b").c_str(), 1);
  ::setenv("SATSIM_SCENARIO_DIR", (here_ / "other").c_str(), 1);  // the older name comes second
  EXPECT_EQ(scenario_data_dir(""), here_ / "b" / "scenarios");
  ::setenv("SATSIM_DATA_DIR", (here_ / "missing").c_str(), 1);
  EXPECT_EQ(error_of(""),
            "<command line>: SATSIM_DATA_DIR: " + (here_ / "missing").string() + " holds no scenarios/ folder");
}

TEST_F(DataDir, AnEmptyVariableIsNotSet) {
  ::setenv("SATSIM_DATA_DIR", "", 1);
  ::setenv("SATSIM_SCENARIO_DIR", (data("c") / "scenarios").c_str(), 1);
  EXPECT_EQ(scenario_data_dir(""), here_ / "c" / "scenarios");  // the scenarios/ folder itself
}

TEST_F(DataDir, SatsimScenarioDirMustBeAFolder) {
  ::setenv("SATSIM_SCENARIO_DIR", (here_ / "missing").c_str(), 1);
  EXPECT_EQ(error_of(""), "<command line>: SATSIM_SCENARIO_DIR: " + (here_ / "missing").string() + " is not a folder");
}

TEST_F(DataDir, TheCurrentFolderWhenItHoldsScenarioSweeps) {
  // Only when nothing beside the executable holds them (the test binary has no share/ beside it).
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  const fs::path beside = exe.parent_path().parent_path() / "share" / "satsim" / "scenarios";
  if (fs::is_directory(beside)) GTEST_SKIP() << beside << " exists";
  fs::create_directories(here_ / "scenarios");  // without sweeps/: not a checkout's scenarios
  EXPECT_EQ(error_of(""), "<command line>: --data-dir: no scenarios/ folder found (looked in " + beside.string() +
                              ", " + (here_ / "scenarios").string() +
                              "); give --data-dir DIR or set SATSIM_DATA_DIR");
  fs::create_directories(here_ / "scenarios" / "sweeps");
  EXPECT_EQ(scenario_data_dir(""), fs::path("scenarios"));
}

}  // namespace
}  // namespace satsim::app
