#include "runner/following/episode_pictures.h"

#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/atomic_file.h"

namespace satsim::runner {
namespace {

// A fresh folder under the system's temporary directory, removed with everything in it
// when the guard goes out of scope (also when rendering throws).
class TempFolder {
 public:
  TempFolder() {
    static std::atomic<unsigned long> counter{0};
    const std::filesystem::path base = std::filesystem::temp_directory_path();
    for (;;) {
      path_ = base / ("satsim-episode-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)));
      if (std::filesystem::create_directory(path_)) break;  // false: left over from another process; try the next
    }
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

std::vector<std::string> add_episode_pictures(OutputSet& out, const std::string& prefix,
                                              const std::vector<car::StepRecord>& records,
                                              const render::EpisodeRenderOptions& options) {
  std::string folder = prefix;
  if (!folder.empty() && folder.back() != '/') folder += '/';
  TempFolder temp;
  const std::vector<std::filesystem::path> written = render::render_episode(records, options, temp.path());
  std::vector<std::pair<std::string, std::string>> files;
  files.reserve(written.size());
  for (const auto& path : written) {
    try {
      files.emplace_back(folder + path.filename().string(), read_file(path, kMaxStateBytes));
    } catch (const std::exception& e) {  // read_file reports an InputError; here it is an I/O failure
      throw std::runtime_error(std::string("episode pictures: ") + e.what());
    }
  }
  std::vector<std::string> names;
  names.reserve(files.size());
  for (auto& [name, bytes] : files) {
    names.push_back(name);
    out.add(name, std::move(bytes));
  }
  return names;
}

std::vector<std::string> add_episode_pictures(OutputSet& out, const std::string& prefix,
                                              const std::vector<car::StepRecord>& records,
                                              const render::EpisodeRenderOptions& options,
                                              const render::SceneOptions& scene) {
  render::EpisodeRenderOptions o = options;
  o.scene = scene;
  return add_episode_pictures(out, prefix, records, o);
}

}  // namespace satsim::runner
