#include "runner/output/run_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <system_error>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/checkpoint/file.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

bool is_within(const fs::path& inner, const fs::path& outer) {
  const fs::path a = resolved_path(inner), b = resolved_path(outer);
  auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return ib == b.end() || (std::next(ib) == b.end() && ib->empty());  // b's trailing "/" is an empty part
}

std::filesystem::path checkpoint_origin_path(const fs::path& dir) { return checkpoint_dir(dir) / "origin"; }

std::string first_line(const fs::path& file) {
  std::string text = read_file(file);
  return text.substr(0, text.find('\n'));
}

const std::string kStagingTag = ".staging.";

// ".NAME.staging.PID" beside `dir`.
// `dir` without a trailing "/": its last part is its name.
fs::path named(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  return d.has_filename() || !d.has_parent_path() ? d : d.parent_path();
}

fs::path staging_path(const fs::path& dir, pid_t pid) {
  return dir.parent_path() / ("." + dir.filename().string() + kStagingTag + std::to_string(pid));
}

void remove_dead_stagings(const fs::path& dir) {
  std::error_code ec;
  const std::string prefix = "." + dir.filename().string() + kStagingTag;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::strtol(pid_text.c_str(), nullptr, 10));
    if (pid == ::getpid() || ::kill(pid, 0) != 0) fs::remove_all(e.path(), ec);  // its writer is gone
  }
}

}  // namespace

fs::path resolved_path(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

fs::path default_out_dir(const fs::path& scenario_file) {
  const fs::path file = fs::absolute(scenario_file).lexically_normal();
  fs::path below;  // the part of `file` below its nearest "scenarios" folder
  for (fs::path up = file.parent_path(), rest = file.filename(); !up.empty() && up != up.root_path();
       rest = up.filename() / rest, up = up.parent_path()) {
    if (up.filename() == "scenarios") {
      below = rest;
      break;
    }
  }
  if (below.empty()) return fs::path("out") / scenario_file.stem();
  return fs::path("out") / below.replace_extension();
}

std::string run_origin(const fs::path& scenario_file) { return resolved_path(scenario_file).string(); }

std::optional<std::string> recorded_origin(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_regular_file(dir / kOriginFile, ec)) return first_line(dir / kOriginFile);
  if (fs::is_regular_file(checkpoint_origin_path(dir), ec)) return first_line(checkpoint_origin_path(dir));
  if (fs::exists(dir / "summary.json", ec) || fs::exists(checkpoint_state_path(dir), ec)) return std::string();
  return std::nullopt;
}

void check_run_folder(const fs::path& dir, const std::string& origin, const std::vector<fs::path>& inputs, bool force,
                      const std::string& flag) {
  auto fail = [&](const std::string& why) { throw InputError({"<command line>", 0, 0}, flag, why); };
  const fs::path where = resolved_path(dir);
  const char* home = std::getenv("HOME");
  const fs::path below_root = where.relative_path();
  const auto depth = std::distance(below_root.begin(), below_root.end());
  if (depth <= 1 || (home != nullptr && *home != '\0' && where == resolved_path(home)))
    fail("refusing " + dir.string() + ": a run replaces its output folder whole, and this one is a system or home "
         "folder; give a folder of its own");
  for (const auto& input : inputs)
    if (is_within(input, dir))
      fail(dir.string() + " holds the input " + input.string() + ", which the run would replace; give another folder");
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_empty(dir, ec)) return;
  const std::optional<std::string> held = recorded_origin(dir);
  if (!held)
    fail(dir.string() + " is not empty and holds no satsim run; give a new or empty folder");
  if (*held == origin || force) return;
  fail(dir.string() + " holds a run of " + (held->empty() ? std::string("an unknown scenario") : *held) +
       "; give another folder, or --force to replace it");
}

void write_checkpoint_origin(const fs::path& dir, const std::string& origin) {
  fs::create_directories(checkpoint_dir(dir));
  write_file_atomic(checkpoint_origin_path(dir), origin + "\n");
}

void replace_folder(const fs::path& folder, const OutputSet& files) {
  const fs::path dir = named(folder);
  remove_dead_stagings(dir);
  const fs::path staging = staging_path(dir, ::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  if (!dir.parent_path().empty()) fs::create_directories(dir.parent_path());
  try {
    files.write_to(staging);
    fs::create_directories(staging);  // an empty set is an empty folder
    if (!fs::exists(dir)) {
      fs::rename(staging, dir);
      return;
    }
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS)
        throw std::system_error(errno, std::generic_category(), "cannot move " + staging.string() + " to " + dir.string());
      // No exchange on this file system: a moment without `dir`, never a mixed one.
      const fs::path old = dir.parent_path() / ("." + dir.filename().string() + ".old." + std::to_string(::getpid()));
      fs::remove_all(old, ec);
      fs::rename(dir, old);
      fs::rename(staging, dir);
      fs::remove_all(old, ec);
      return;
    }
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::remove_all(staging, ec);  // now the previous content
}

}  // namespace satsim::runner
