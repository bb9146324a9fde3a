#include "runner/sweep/runs.h"

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {

bool run_finished(const std::filesystem::path& run_dir, const std::string& marker) {
  const auto path = run_dir / "done";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return read_file(path) == marker;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace satsim::runner
