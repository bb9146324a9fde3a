#pragma once
// The satsim subcommands. Each returns the process exit code: 0 success, 1 a
// failure while running, 2 bad input (a file, a flag), with a one-line message.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace satsim::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

struct RunOptions {
  std::string file;                     // empty with resume_dir: resume_dir/checkpoint/scenario.toml
  std::string out_dir;                  // default: runner::default_out_dir(file), or resume_dir
  bool force = false;                   // replace a folder holding another scenario's run
  int threads = 0;                      // 0 = all cores
  std::optional<std::uint64_t> seed;    // overrides the scenario's seed
  std::vector<std::string> overrides;   // "key.path=value"
  bool quiet = false;
  std::string progress = "auto";        // auto, always or never (app/progress_line.h)
  std::string resume_dir;               // continue the interrupted run in this folder (its checkpoint/)
};
// Runs a scenario; on SIGINT / SIGTERM saves a checkpoint, says how to continue, and
// returns 128 + the signal.
int run_command(const RunOptions& options);

int validate_command(const std::vector<std::string>& files, const std::vector<std::string>& overrides);

struct CheckOptions {
  std::vector<std::string> files;
  std::string junit;      // JUnit XML report path; empty = none
  bool update = false;    // rewrite expected hashes that differ
  int threads = 0;        // 0 = all cores
  bool quiet = false;
};
// Runs each scenario and checks its [expectations] (runner/check/check.h): 0 all passed,
// 1 an expectation failed, 2 bad input.
int check_command(const CheckOptions& options);

struct RenderOptions {
  std::vector<std::string> logs;  // car-following step logs (sim/car/step_log.h CSV)
  std::string out_dir;            // one log: its pictures here; several: in out_dir/<log file stem>/
  double every_s = 5.0;           // periodic snapshots every N s; <= 0: events only
  std::string camera = "chase";   // chase, side or top
  int width_px = 640;             // snapshot size
  int height_px = 360;
};
// Draws snapshots and filmstrips of saved logs without simulating (runner/following/episode_pictures.h).
int render_command(const RenderOptions& options);

struct BenchPaperOptions {
  int learners = 0;              // 0 = the default scale (runner/paper/sweeps.h)
  int epochs = 0;                // 0 = the default
  std::vector<std::string> sections;  // empty = 4.2 4.3 4.4
  std::string out_dir;           // default: out/bench-paper; with --from: the first --from folder
  int threads = 0;
  std::string shard;             // "I/N": only that shard of the runs; then report with --from
  std::string emit;              // "slurm" or "parallel": write a cluster script into out_dir instead
  std::size_t shards = 0;        // --emit: number of shards (0 = one per run)
  std::string partition;         // --emit slurm, as for satsim sweep
  std::string time = "04:00:00";
  int cpus = 2;
  int jobs = 0;                  // --emit parallel
  std::vector<std::string> from; // report from these finished folders (one, or one per shard) without running
  bool quiet = false;            // no progress line, no report on stdout
  std::string progress = "auto"; // auto, always or never (app/progress_line.h)
  std::string data_dir;          // holds scenarios/ (app/data_dir.h); empty: found as that header says
};
// The paper's Section 4 as sweeps (docs/SWEEPS.md, "The paper as sweeps").
int bench_paper_command(const BenchPaperOptions& options);

struct SweepOptions {
  std::string file;              // sweep file (docs/SWEEPS.md)
  std::string out_dir;           // default: runner::default_out_dir(file)
  int threads = 0;               // 0 = all cores; results do not depend on it
  std::string shard;             // "I/N": only runs with index % N == I; empty = all
  std::string emit;              // "slurm" or "parallel": print a script instead of running
  std::size_t shards = 0;        // --emit: shards (0 = one per run, at most 32)
  std::string partition;         // --emit slurm: empty = the cluster's default
  std::string time = "04:00:00"; // --emit slurm: per array task
  int cpus = 2;                  // --emit slurm: CPUs per array task
  int jobs = 0;                  // --emit parallel: shards at once (0 = one per core)
  bool quiet = false;
  std::string progress = "auto"; // auto, always or never (app/progress_line.h)
};
int sweep_command(const SweepOptions& options);

struct MergeOptions {
  std::vector<std::string> dirs;  // output folders of one sweep's shards
  std::string out_dir;            // default: the first folder
};
// Writes results.csv and report.md of a sweep from its shards (runner/sweep/gridworld_merge.h).
int merge_command(const MergeOptions& options);

// Threads to use for a request of `requested` (0 = hardware concurrency).
int resolve_threads(int requested);

// Reports a std::bad_alloc as one line, "CONTEXT: out of memory (std::bad_alloc)", and
// returns kExitFailure: running out of memory is a failure of the run, not bad input.
int out_of_memory(const std::string& context);

}  // namespace satsim::app
