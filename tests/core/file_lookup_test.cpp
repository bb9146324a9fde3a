#include "core/file_lookup.h"
#include "tests/support/scratch_dir.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace satsim {
namespace {

TEST(RegularFileProblem, NamesWhyAFileCannotBeUsed) {
  const auto dir = test::fresh_dir("satsim_file_lookup", "why", true);
  std::ofstream(dir / "f") << "x";
  EXPECT_EQ(regular_file_problem(dir / "f", "absent"), "");
  EXPECT_EQ(regular_file_problem(dir / "g", "absent"), "absent");
  EXPECT_EQ(regular_file_problem(dir, "absent"), "absent");             // a folder is not a file
  EXPECT_EQ(regular_file_problem(dir / "f" / "g", "absent"), "absent");  // through a file: nothing there
  // 300 bytes is longer than a file name may be (255 here): the system's reason, not an exception.
  EXPECT_EQ(regular_file_problem(dir / std::string(300, 'x'), "absent"), "File name too long");
  std::filesystem::create_symlink("loop", dir / "loop");
  EXPECT_EQ(regular_file_problem(dir / "loop", "absent"), "Too many levels of symbolic links");
}

}  // namespace
}  // namespace satsim
