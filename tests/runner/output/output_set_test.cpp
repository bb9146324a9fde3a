// runner/output/output_set.h: files gathered in memory, written together, and the folder
// checked before any work.
#include "runner/output/output_set.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

TEST(OutputSet, AddReplacesAndWriteToMakesSubFolders) {
  OutputSet s;
  s.add("summary.json", "{}");
  s.add("pictures/a.png", "png");
  s.add("summary.json", "{\"x\": 1}");  // the later one wins
  EXPECT_EQ(s.files().size(), 2u);
  EXPECT_TRUE(s.contains("pictures/a.png"));
  EXPECT_FALSE(s.contains("pictures"));
  const auto dir = test::fresh_dir("satsim_output_set", "write");
  s.write_to(dir);
  EXPECT_EQ(read_file(dir / "summary.json"), "{\"x\": 1}");
  EXPECT_EQ(read_file(dir / "pictures/a.png"), "png");
  std::filesystem::remove_all(dir);
}

TEST(OutputFolder, IsCheckedBeforeAnyWorkAndLeavesNothing) {
  const auto dir = test::fresh_dir("satsim_output_folder", "check", true);
  EXPECT_EQ(test::input_error_of([&] { check_output_folder(dir / "new/deeper", "--out"); }), test::kNoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));  // the probe folder is gone again
  write_file_atomic(dir / "f", "x");
  EXPECT_EQ(test::input_error_of([&] { check_output_folder(dir / "f", "--out"); }),
            "<command line>: --out: " + (dir / "f").string() + " is a file, not a folder");
  EXPECT_EQ(test::input_error_of([&] { check_output_folder("", "--out"); }), "<command line>: --out: must not be empty");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace satsim::runner
