#pragma once
// The files of one run, gathered in memory and written together at the end, each
// through a temporary name and a rename: a run that fails leaves nothing behind,
// and a reader never sees a half-written file.

#include <filesystem>
#include <map>
#include <string>

namespace satsim::runner {

class OutputSet {
 public:
  // Adds (or replaces) a file; `name` is relative to the output folder and may name sub-folders.
  void add(const std::string& name, std::string contents);
  bool contains(const std::string& name) const { return files_.count(name) != 0; }
  const std::map<std::string, std::string>& files() const { return files_; }

  // Creates `dir` (and sub-folders) and writes every file atomically.
  void write_to(const std::filesystem::path& dir) const;

 private:
  std::map<std::string, std::string> files_;  // ordered: writing order is reproducible
};

}  // namespace satsim::runner
