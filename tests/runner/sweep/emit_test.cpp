// Cluster scripts of a sweep: the Slurm job array and the GNU parallel line.

#include <gtest/gtest.h>

#include "runner/sweep/emit.h"

namespace satsim::runner {
namespace {

EmitOptions options() {
  EmitOptions o;
  o.satsim = "/opt/satsim/bin/satsim";
  o.sweep_file = "/home/me/sweeps/section 4.3.toml";  // a space: quoted
  o.out_dir = "/scratch/me/s43";
  o.job_name = "satsim-section_4.3";
  return o;
}

TEST(SweepEmit, SlurmJobArrayOneTaskPerShard) {
  EmitOptions o = options();
  o.shards = 4;
  o.partition = "cpu";
  EXPECT_EQ(slurm_script(o, 280),
            "#!/bin/bash\n"
            "# 280 runs in 4 shards, one array task each. Submit: sbatch THIS_FILE\n"
            "# When all tasks are done: /opt/satsim/bin/satsim merge /scratch/me/s43\n"
            "#SBATCH --job-name=satsim-section_4.3\n"
            "#SBATCH --array=0-3\n"
            "#SBATCH --cpus-per-task=2\n"
            "#SBATCH --time=04:00:00\n"
            "#SBATCH --partition=cpu\n"
            "#SBATCH --output=satsim-section_4.3-%A_%a.log\n"
            "set -euo pipefail\n"
            "exec /opt/satsim/bin/satsim sweep '/home/me/sweeps/section 4.3.toml' --out /scratch/me/s43 --threads "
            "\"${SLURM_CPUS_PER_TASK:-2}\" --shard \"${SLURM_ARRAY_TASK_ID}/4\"\n");
}

TEST(SweepEmit, DefaultShardsAreOnePerRunUpTo32) {
  EmitOptions o = options();
  EXPECT_EQ(emit_shards(o, 5), 5u);
  EXPECT_EQ(emit_shards(o, 280), 32u);
  o.shards = 10;
  EXPECT_EQ(emit_shards(o, 3), 3u);
  EXPECT_NE(slurm_script(options(), 280).find("#SBATCH --array=0-31\n"), std::string::npos);
  EXPECT_EQ(slurm_script(options(), 280).find("--partition"), std::string::npos);  // the cluster's default
}

TEST(SweepEmit, GnuParallelLineThenMerge) {
  EmitOptions o = options();
  o.shards = 3;
  o.jobs = 2;
  EXPECT_EQ(parallel_command(o, 16),
            "parallel --halt now,fail=1 --jobs 2 /opt/satsim/bin/satsim sweep '/home/me/sweeps/section 4.3.toml' "
            "--out /scratch/me/s43 --threads 1 --shard {}/3 ::: 0 1 2 && /opt/satsim/bin/satsim merge "
            "/scratch/me/s43\n");
}

TEST(SweepEmit, TheParallelScriptSaysHowToGetGnuParallel) {
  EmitOptions o = options();
  o.shards = 3;
  const std::string script = parallel_script(o, 16);
  EXPECT_EQ(script.substr(0, script.find('\n', script.find('\n') + 1) + 1),
            "#!/bin/sh\ncommand -v parallel >/dev/null 2>&1 || { echo \"$0: needs GNU parallel (Debian: apt-get "
            "install parallel; tools/install-deps.sh installs it)\" >&2; exit 127; }\n");
  EXPECT_EQ(script.substr(script.find("parallel --halt")), parallel_command(o, 16));
}

TEST(SweepEmit, ShellQuoting) {
  EXPECT_EQ(shell_quote("/a/b-c_d.toml"), "/a/b-c_d.toml");
  EXPECT_EQ(shell_quote("it's here"), "'it'\\''s here'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
}

}  // namespace
}  // namespace satsim::runner
