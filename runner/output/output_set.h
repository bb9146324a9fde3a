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

// Checks, before any work, that `dir` can be an output folder: it is a folder that a file
// can be created in, or it can be created (a folder under one that exists). Probes by
// creating and removing a file (or the first missing folder), so it leaves nothing behind
// and knows what permission bits cannot tell (read-only mounts, /proc, root's rights).
// Throws InputError at "<command line>" naming `flag` ("--out"): "--out: /tmp/f is a
// file, not a folder".
void check_output_folder(const std::filesystem::path& dir, const std::string& flag);

}  // namespace satsim::runner
