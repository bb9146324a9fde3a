#pragma once
// Scripts that run a sweep's shards elsewhere (docs/SWEEPS.md, "Clusters"): a Slurm
// job array (one array task per shard) and a GNU parallel command line. Both end
// with, or name, the `satsim merge` that gathers the shards.

#include <cstddef>
#include <string>

namespace satsim::runner {

struct EmitOptions {
  std::string satsim = "satsim";   // the executable, as the jobs should call it
  std::string sweep_file;          // paths as the jobs should see them (absolute is safest)
  std::string out_dir;
  std::string job_name = "satsim-sweep";
  // What a shard runs after the executable, before `--out DIR --threads T --shard I/N`,
  // as shell text; empty: `sweep <sweep_file>`. And what gathers the shards; empty:
  // `merge <out_dir>`. (satsim bench paper: `bench paper --learners K ...` and
  // `bench paper --from DIR`.)
  std::string shard_command;
  std::string finish_command;
  std::size_t shards = 0;          // 0 = one per run, at most kDefaultMaxShards
  // Slurm
  std::string partition;           // empty: the cluster's default partition
  std::string time = "04:00:00";   // per array task
  int cpus = 2;                    // per array task; the shard runs on as many threads
  // GNU parallel
  int jobs = 0;                    // shards at once; 0 = parallel's default (one per core)
};

inline constexpr std::size_t kDefaultMaxShards = 32;

// Shards for `runs` runs under `options` (at least 1, at most runs).
std::size_t emit_shards(const EmitOptions& options, std::size_t runs);

std::string slurm_script(const EmitOptions& options, std::size_t runs);
std::string parallel_command(const EmitOptions& options, std::size_t runs);
// The same as an executable script: it first says how to get GNU parallel when it is missing.
std::string parallel_script(const EmitOptions& o, std::size_t runs);

// `text` quoted for a POSIX shell (single quotes unless it is plainly safe).
std::string shell_quote(const std::string& text);

}  // namespace satsim::runner
