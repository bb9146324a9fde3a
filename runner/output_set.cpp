#include "runner/output_set.h"

#include "core/atomic_file.h"

namespace satsim::runner {

void OutputSet::add(const std::string& name, std::string contents) { files_[name] = std::move(contents); }

void OutputSet::write_to(const std::filesystem::path& dir) const {
  for (const auto& [name, contents] : files_) {
    const std::filesystem::path path = dir / name;
    std::filesystem::create_directories(path.parent_path());
    write_file_atomic(path, contents);
  }
}

}  // namespace satsim::runner
