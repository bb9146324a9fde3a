// `satsim validate FILE` (runner/check/validate_file.h): a scenario file gives no run count,
// a sweep file its number of runs; a file that is neither keeps the scenario's error, and a
// scenario that loads but whose worlds cannot be drawn fails too.

#include "runner/check/validate_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

const test::ScratchRoot kRoot("satsim_validate_file_test");
const fs::path kScenarios = fs::path(SATSIM_SOURCE_DIR) / "scenarios";

// `text` as `name` in a folder of its own for the running test.
std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = kRoot.fresh_for_test();
  fs::create_directories(dir);
  write_file_atomic(dir / name, text);
  return (dir / name).string();
}

// A small sweep over the shipped Section 4.3 base, with `axes` as its [axes] table.
std::string sweep_text(const std::string& axes) {
  return "base = \"" + (kScenarios / "paper" / "section4_3.toml").string() +
         "\"\nseeds = 2\n\n[axes]\n" + axes;
}

TEST(ValidateFile, AScenarioFileGivesNoRunCount) {
  const std::string file = (kScenarios / "gridworld" / "figure1.toml").string();
  EXPECT_EQ(validate_file(file, {}), std::nullopt);
  EXPECT_EQ(validate_file(file, {{"world.rc", "0.6"}}), std::nullopt);
}

TEST(ValidateFile, ASweepFileGivesItsNumberOfRuns) {
  // 3 slip levels x 2 densities x 2 seeds = 12 runs.
  const std::string file =
      write("sweep.toml", sweep_text("\"world.rc\" = [0.6, 0.9, 0.99]\n\"world.random.obstacles\" = [5, 15]\n"));
  EXPECT_EQ(validate_file(file, {}), std::optional<std::size_t>(12));
}

TEST(ValidateFile, AFileThatIsNeitherKeepsTheScenariosError) {
  // No mode and no base: the scenario's complaint about `mode`, not the sweep's about `base`.
  const std::string file = write("neither.toml", "name = \"neither\"\n");
  const std::string error = test::input_error_of([&] { validate_file(file, {}); });
  EXPECT_EQ(error.rfind(file + ":", 0), 0u) << error;
  EXPECT_NE(error.find("mode: is required"), std::string::npos) << error;
  EXPECT_EQ(error.find("base"), std::string::npos) << error;
}

TEST(ValidateFile, OverridesMakeAFileAScenarioFile) {
  // --set applies to scenarios only: a sweep file given overrides is refused as a scenario without `mode`.
  const std::string file = write("sweep.toml", sweep_text("\"world.rc\" = [0.6, 0.9]\n"));
  const std::string error = test::input_error_of([&] { validate_file(file, {{"world.rc", "0.6"}}); });
  EXPECT_NE(error.find("mode: is required"), std::string::npos) << error;
}

TEST(ValidateFile, EveryRunOfASweepIsCheckedAndItsErrorLocatedInTheSweepFile) {
  // The axis is line 5 (after base, seeds, a blank line and [axes]); its value 7 starts at column 20 of
  // `"world.rc" = [0.6, 7]`. A slip probability of 7 is out of range: runs 0 and 1 (two seeds of 0.6) load,
  // run 2 (the first of 7) does not.
  const std::string file = write("bad_value.toml", sweep_text("\"world.rc\" = [0.6, 7]\n"));
  const std::string error = test::input_error_of([&] { validate_file(file, {}); });
  EXPECT_EQ(error.rfind(file + ":5:20: world.rc: ", 0), 0u) << error;
  EXPECT_NE(error.find("(run r0002-"), std::string::npos) << error;
  // A key the base scenario does not have, located at its value (column 17 of `"world.nope" = [1]`), in run 0.
  const std::string unknown = write("bad_key.toml", sweep_text("\"world.nope\" = [1]\n"));
  const std::string unknown_error = test::input_error_of([&] { validate_file(unknown, {}); });
  EXPECT_EQ(unknown_error.rfind(unknown + ":5:17: world.nope: unknown key", 0), 0u) << unknown_error;
  EXPECT_NE(unknown_error.find("(run r0000-"), std::string::npos) << unknown_error;
}

TEST(ValidateFile, AScenarioWhoseWorldsCannotBeDrawnFails) {
  // 3 x 3 cells with 7 obstacles loads (at most 9 - 2), but the start and goal corners are then walled in:
  // no draw connects them.
  const std::string file = write("walled.toml",
                                 "mode = \"gridworld\"\n[world]\nrc = 0.9\n[world.random]\nwidth = 3\nheight = 3\n"
                                 "obstacles = 7\nworlds = 1\n[learner]\nalgorithms = [\"satisficing\"]\n");
  try {
    validate_file(file, {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("random world 3x3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace satsim::runner
