#pragma once
// The output folder of one `satsim run` (README.md, "Outputs"): its default place, whose
// run it holds, and how a finished run replaces it whole.
//
// A folder holds one whole run or none: outputs are written into a staging sibling
// (".NAME.staging.PID") and exchanged with the folder in one rename at the end, so a
// rerun with fewer algorithms leaves none of the old tables, and a run that fails leaves
// the previous one intact. Each run records the scenario file it came from in
// `.satsim-run`; an interrupted run records it in checkpoint/origin, so that `--resume`
// finishes a folder with the same record as an uninterrupted run.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runner/output/output_set.h"

namespace satsim::runner {

inline constexpr const char* kOriginFile = ".satsim-run";

// out/<path below the nearest enclosing folder named "scenarios", without .toml>
// (scenarios/gridworld/figure1.toml -> out/gridworld/figure1), else out/<file stem>.
std::filesystem::path default_out_dir(const std::filesystem::path& scenario_file);

// `p` absolute, with its links resolved as far as they exist; lexically normal when the
// file system cannot look it up (a name too long), so that comparing two never throws.
std::filesystem::path resolved_path(const std::filesystem::path& p);

// What `.satsim-run` records: the absolute, normalised path of the scenario file.
std::string run_origin(const std::filesystem::path& scenario_file);

// The origin recorded in `dir` by a finished run (its `.satsim-run`) or an interrupted one
// (checkpoint/origin); "" when it holds a run of an older satsim (a summary.json or a
// checkpoint, no record); nullopt when it holds no run.
std::optional<std::string> recorded_origin(const std::filesystem::path& dir);

// Checks, before any work, that a new run of `origin` may replace `dir`; throws InputError
// at "<command line>" naming `flag`. Refused: a file system root or one folder below it
// ("/", "/home") and the home folder; a folder holding one of `inputs` (it would be
// replaced); a non-empty folder that holds no run; a run of another scenario file, unless
// `force`.
void check_run_folder(const std::filesystem::path& dir, const std::string& origin,
                      const std::vector<std::filesystem::path>& inputs, bool force, const std::string& flag);

// Writes checkpoint/origin of an interrupted run (the record --resume carries on).
void write_checkpoint_origin(const std::filesystem::path& dir, const std::string& origin);

// Writes `files` as the whole content of `dir`: into a staging sibling, then exchanged
// with `dir` (renameat2 RENAME_EXCHANGE; two renames where the file system has no
// exchange), and the previous content removed. Staging folders of dead processes beside
// `dir` are removed first.
void replace_folder(const std::filesystem::path& dir, const OutputSet& files);

}  // namespace satsim::runner
