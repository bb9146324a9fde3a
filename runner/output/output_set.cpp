#include "runner/output/output_set.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {

void OutputSet::add(const std::string& name, std::string contents) { files_[name] = std::move(contents); }

void OutputSet::write_to(const std::filesystem::path& dir) const {
  for (const auto& [name, contents] : files_) {
    const std::filesystem::path path = dir / name;
    std::filesystem::create_directories(path.parent_path());
    write_file_atomic(path, contents);
  }
}

void check_output_folder(const std::filesystem::path& dir, const std::string& flag) {
  auto fail = [&](const std::string& why) { throw InputError({"<command line>", 0, 0}, flag, why); };
  auto reason = [](int error) {
    // /proc and its like answer a new name with "No such file or directory".
    return error == ENOENT ? std::string("the file system takes no new files there")
                           : std::generic_category().message(error);
  };
  if (dir.empty()) fail("must not be empty");
  // The deepest part of the path that exists, and the folder just below it that does not.
  std::filesystem::path existing = dir, first_missing;
  struct stat st {};
  const std::string name = dir.string();
  while (::stat(existing.c_str(), &st) != 0) {
    const int error = errno;
    std::filesystem::path up = existing.parent_path();
    if (up.empty()) up = ".";
    if ((error != ENOENT && error != ENOTDIR) || up == existing) fail("cannot use " + name + ": " + reason(error));
    first_missing = existing;
    existing = up;
  }
  if (!S_ISDIR(st.st_mode)) {
    const std::string what =
        existing.string() + (S_ISREG(st.st_mode) ? " is a file, not a folder" : " is not a folder");
    fail(first_missing.empty() ? what : "cannot create " + name + ": " + what);
  }
  if (first_missing.empty()) {  // an existing folder: can a file be made in it?
    const std::filesystem::path probe = dir / (".satsim-probe." + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    const int error = errno;
    if (fd < 0) fail("cannot write into " + name + ": " + reason(error));
    ::close(fd);
    ::unlink(probe.c_str());
    return;
  }
  if (::mkdir(first_missing.c_str(), 0777) != 0) {
    const int error = errno;
    if (error == EEXIST) return;  // made meanwhile (another shard of a sweep)
    fail("cannot create " + name + ": " + reason(error));
  }
  ::rmdir(first_missing.c_str());
}

}  // namespace satsim::runner
