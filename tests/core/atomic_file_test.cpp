#include "core/atomic_file.h"
#include "tests/support/scratch_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace satsim {
namespace {

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("satsim_read_file", name, true); }

std::string error_of(const std::filesystem::path& p, std::uintmax_t max_bytes = kMaxInputBytes) {
  try {
    (void)read_file(p, max_bytes);
  } catch (const ReadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadFile, ReadsAWholeRegularFile) {
  const auto dir = fresh_dir("whole");
  const std::string bytes = std::string("a\0b\nc", 5) + std::string(200000, 'x');  // NULs and more than one buffer
  write_file_atomic(dir / "f", bytes);
  EXPECT_EQ(read_file(dir / "f"), bytes);
  write_file_atomic(dir / "empty", "");
  EXPECT_EQ(read_file(dir / "empty"), "");
  std::filesystem::remove_all(dir);
}

TEST(ReadFile, SaysWhyAFileCannotBeRead) {
  const auto dir = fresh_dir("why");
  EXPECT_EQ(error_of(dir / "none"), (dir / "none").string() + ": cannot read file: No such file or directory");
  EXPECT_EQ(error_of(dir), dir.string() + ": cannot read file: it is a folder");
  EXPECT_EQ(error_of(dir / "none" / "x"), (dir / "none/x").string() + ": cannot read file: No such file or directory");
  write_file_atomic(dir / "f", "x");
  EXPECT_EQ(error_of(dir / "f" / "x"), (dir / "f/x").string() + ": cannot read file: Not a directory");
  try {
    (void)read_file(dir);
  } catch (const ReadError& e) {
    EXPECT_EQ(e.reason(), "it is a folder");
    EXPECT_EQ(e.where().line, 0);
  }
  std::filesystem::remove_all(dir);
}

// /dev/zero never ends (std::bad_alloc after all memory); a FIFO without a writer blocks
// open() forever. Both are refused before they are opened.
TEST(ReadFile, DevicesAndFifosAreRefusedWithoutOpeningThem) {
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: cannot read file: it is a character device, not a regular file");
  EXPECT_EQ(error_of("/dev/null"), "/dev/null: cannot read file: it is a character device, not a regular file");
  const auto dir = fresh_dir("fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_EQ(error_of(dir / "pipe"),
            (dir / "pipe").string() + ": cannot read file: it is a FIFO (a named pipe), not a regular file");
  std::filesystem::remove_all(dir);
}

TEST(ReadFile, FilesAboveTheLimitAreRefusedBeforeReading) {
  const auto dir = fresh_dir("limit");
  write_file_atomic(dir / "ten", "0123456789");
  EXPECT_EQ(read_file(dir / "ten", 10), "0123456789");
  EXPECT_EQ(error_of(dir / "ten", 9),
            (dir / "ten").string() + ": cannot read file: it is 10 bytes; satsim reads at most 9 bytes");
  // A sparse file of 64 MiB + 1 takes no disk space and is never read.
  {
    std::ofstream(dir / "big").put('x');
  }
  std::filesystem::resize_file(dir / "big", kMaxInputBytes + 1);
  EXPECT_EQ(error_of(dir / "big"),
            (dir / "big").string() + ": cannot read file: it is 67108865 bytes; satsim reads at most 64 MiB");
  EXPECT_EQ(read_file(dir / "big", kMaxStateBytes).size(), kMaxInputBytes + 1);  // a checkpoint may be that large
  std::filesystem::remove_all(dir);
}

TEST(ReadFile, FilesThatReportNoSizeAreReadUpToTheLimit) {
  // /proc files are regular files of size 0 with contents.
  EXPECT_NE(read_file("/proc/self/status").find("Name:"), std::string::npos);
  const std::string e = error_of("/proc/self/status", 4);
  EXPECT_EQ(e.substr(0, 43), "/proc/self/status: cannot read file: it is ") << e;
  EXPECT_NE(e.find(" bytes; satsim reads at most 4 bytes"), std::string::npos) << e;
}

TEST(WriteFileAtomic, NamesTheFileAndTheReason) {
  const auto dir = fresh_dir("write");
  try {
    write_file_atomic(dir / "none" / "f", "x");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + (dir / "none/f").string() + ": No such file or directory");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace satsim
