#pragma once
// Folders for tests that write files. Test binaries run in parallel (ctest -j), so every
// name carries the process id.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace satsim::test {

// `<system temp>/<prefix>_<name>_<pid>`, emptied; created too when `create`.
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name, bool create = false) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

// One folder for all of a test binary's files, removed when the binary exits; fresh(name)
// is an emptied folder inside it (not created), fresh_for_test() the one named after the
// running test (not created either, in the root, which is).
class ScratchRoot {
 public:
  explicit ScratchRoot(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))) {}
  ~ScratchRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path fresh(const std::string& name) const {
    const auto dir = path_ / name;
    std::filesystem::remove_all(dir);
    return dir;
  }
  std::filesystem::path fresh_for_test() const {
    std::filesystem::create_directories(path_);
    return fresh(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }

 private:
  std::filesystem::path path_;
};

}  // namespace satsim::test
