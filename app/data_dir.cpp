#include "app/data_dir.h"

#include <cstdlib>
#include <system_error>
#include <vector>

#include "core/input_error.h"

namespace satsim::app {

std::filesystem::path scenario_data_dir(const std::string& data_dir_flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto holds = [&](const fs::path& scenarios) { return fs::is_directory(scenarios, ec); };
  if (!data_dir_flag.empty()) {
    const fs::path s = fs::path(data_dir_flag) / "scenarios";
    if (holds(s)) return s;
    throw InputError({"<command line>", 0, 0}, "--data-dir", data_dir_flag + " holds no scenarios/ folder");
  }
  if (const char* env = std::getenv("SATSIM_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path s = fs::path(env) / "scenarios";
    if (holds(s)) return s;
    throw InputError({"<command line>", 0, 0}, "SATSIM_DATA_DIR", std::string(env) + " holds no scenarios/ folder");
  }
  if (const char* env = std::getenv("SATSIM_SCENARIO_DIR"); env != nullptr && *env != '\0') {
    if (holds(env)) return fs::path(env);
    throw InputError({"<command line>", 0, 0}, "SATSIM_SCENARIO_DIR", std::string(env) + " is not a folder");
  }
  std::vector<fs::path> tried;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path s = exe.parent_path().parent_path() / "share" / "satsim" / "scenarios";
    if (holds(s)) return s;
    tried.push_back(s);
  }
  const fs::path here = fs::path("scenarios");
  if (holds(here / "sweeps")) return here;
  tried.push_back(fs::absolute(here, ec));
  std::string where;
  for (const auto& t : tried) where += (where.empty() ? "" : ", ") + t.string();
  throw InputError({"<command line>", 0, 0}, "--data-dir",
                   "no scenarios/ folder found (looked in " + where + "); give --data-dir DIR or set SATSIM_DATA_DIR");
}

}  // namespace satsim::app
