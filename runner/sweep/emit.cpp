#include "runner/sweep/emit.h"

#include <algorithm>

namespace satsim::runner {

std::string shell_quote(const std::string& text) {
  const bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("/._-+:=@%,").find(c) != std::string_view::npos;
  });
  if (safe) return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

namespace {

std::string shard_command(const EmitOptions& o) {
  return o.shard_command.empty() ? "sweep " + shell_quote(o.sweep_file) : o.shard_command;
}

std::string finish_command(const EmitOptions& o) {
  return o.finish_command.empty() ? "merge " + shell_quote(o.out_dir) : o.finish_command;
}

}  // namespace

std::size_t emit_shards(const EmitOptions& o, std::size_t runs) {
  const std::size_t want = o.shards > 0 ? o.shards : kDefaultMaxShards;
  return std::max<std::size_t>(1, std::min(want, runs));
}

std::string slurm_script(const EmitOptions& o, std::size_t runs) {
  const std::size_t n = emit_shards(o, runs);
  const std::string out = shell_quote(o.out_dir);
  std::string s = "#!/bin/bash\n"
                  "# " + std::to_string(runs) + " runs in " + std::to_string(n) +
                  " shards, one array task each. Submit: sbatch THIS_FILE\n"
                  "# When all tasks are done: " + shell_quote(o.satsim) + " " + finish_command(o) + "\n"
                  "#SBATCH --job-name=" + o.job_name + "\n"
                  "#SBATCH --array=0-" + std::to_string(n - 1) + "\n"
                  "#SBATCH --cpus-per-task=" + std::to_string(o.cpus) + "\n"
                  "#SBATCH --time=" + o.time + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  // Slurm opens the log before the job runs, so it goes to the submit folder, which exists.
  s += "#SBATCH --output=" + o.job_name + "-%A_%a.log\n"
       "set -euo pipefail\n"
       "exec " + shell_quote(o.satsim) + " " + shard_command(o) + " --out " + out +
       " --threads \"${SLURM_CPUS_PER_TASK:-" + std::to_string(o.cpus) + "}\" --shard \"${SLURM_ARRAY_TASK_ID}/" +
       std::to_string(n) + "\"\n";
  return s;
}

std::string parallel_command(const EmitOptions& o, std::size_t runs) {
  const std::size_t n = emit_shards(o, runs);
  std::string s = "parallel --halt now,fail=1";
  if (o.jobs > 0) s += " --jobs " + std::to_string(o.jobs);
  (s += ' ') += shell_quote(o.satsim) + " " + shard_command(o) + " --out " + shell_quote(o.out_dir) +
       " --threads 1 --shard {}/" + std::to_string(n) + " :::";
  for (std::size_t i = 0; i < n; ++i) (s += ' ') += std::to_string(i);
  s += " && " + shell_quote(o.satsim) + " " + finish_command(o) + "\n";
  return s;
}

std::string parallel_script(const EmitOptions& o, std::size_t runs) {
  return "#!/bin/sh\n"
         "command -v parallel >/dev/null 2>&1 || { echo \"$0: needs GNU parallel (Debian: apt-get install parallel; "
         "tools/install-deps.sh installs it)\" >&2; exit 127; }\n" +
         parallel_command(o, runs);
}

}  // namespace satsim::runner
