// `satsim sweep` and `satsim merge` (docs/SWEEPS.md): expand a sweep file, run its
// runs (or a shard of them) resumably, emit cluster scripts, gather shard outputs.

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>

#include "app/commands.h"
#include "app/progress_line.h"
#include "app/sweep_progress.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/mode_dispatch.h"
#include "runner/output/output_set.h"
#include "runner/output/run_folder.h"
#include "runner/sweep/emit.h"
#include "runner/sweep/file.h"
#include "runner/sweep/merge_hint.h"
#include "runner/sweep/plan.h"

namespace satsim::app {
namespace {

std::string absolute_text(const std::filesystem::path& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

std::string job_name(const std::string& name) {
  std::string out = "satsim-";
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_') ? c : '_';
  return out;
}

int emit(const SweepOptions& o, const runner::SweepSpec& spec, const runner::SweepPlan& plan) {
  runner::EmitOptions e;
  e.satsim = self_executable();
  e.sweep_file = absolute_text(o.file);
  e.out_dir = absolute_text(o.out_dir.empty() ? runner::default_out_dir(o.file) : std::filesystem::path(o.out_dir));
  e.job_name = job_name(spec.name);
  e.shards = o.shards;
  e.partition = o.partition;
  e.time = o.time;
  e.cpus = o.cpus;
  e.jobs = o.jobs;
  const bool slurm = o.emit == "slurm";
  const std::string text = slurm ? runner::slurm_script(e, plan.runs.size()) : runner::parallel_script(e, plan.runs.size());
  if (o.out_dir.empty()) {
    std::printf("%s", text.c_str());
    return kExitOk;
  }
  const auto file = std::filesystem::path(e.out_dir) / (slurm ? "sweep.slurm" : "sweep_parallel.sh");
  std::filesystem::create_directories(e.out_dir);
  write_file_atomic(file, text);
  if (!slurm) std::filesystem::permissions(file, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  std::printf("wrote %s (%zu runs in %zu shards)\n", file.string().c_str(), plan.runs.size(),
              runner::emit_shards(e, plan.runs.size()));
  return kExitOk;
}

void write_tables(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
  const auto tables = runner::merge_sweep(dirs);
  runner::OutputSet files;
  files.add("results.csv", tables.results_csv);
  files.add("report.md", tables.report_md);
  for (const auto& [name, png] : tables.figures) files.add(name, png);
  files.write_to(out);
}

}  // namespace

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("satsim") : p.string();
}

std::function<void(const runner::SweepProgress&)> sweep_progress_line(ProgressMode mode) {
  auto line = std::make_shared<ProgressLine>(ProgressLine::on_stderr(mode));
  if (!line->enabled()) return {};
  return [line](const runner::SweepProgress& p) {
    const std::string runs = "(" + std::to_string(p.done) + "/" + std::to_string(p.pending) + " runs)";
    // Within a run too: a gridworld sweep counts learners. Its 100 % line is the last one a
    // line shows, so it waits for the last run to be written, not for its last learner.
    if (p.learners_total > 0)
      line->show(p.done == p.pending ? p.learners_total : std::min(p.learners_done, p.learners_total - 1),
                 p.learners_total, "learners", p.eta_s, runs, p.learners_resumed);
    else
      line->show(p.done, p.pending, "runs");
  };
}

int sweep_command(const SweepOptions& o) {
  runner::SweepSpec spec;
  runner::SweepPlan plan;
  runner::SweepScenarios scenarios;
  runner::Shard shard;
  try {
    if (!o.shard.empty()) shard = runner::parse_shard(o.shard);
    spec = runner::read_sweep_file(o.file);
    plan = runner::expand_sweep(spec);
    scenarios = runner::load_sweep_run_scenarios(spec, plan);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }
  const std::filesystem::path out = o.out_dir.empty() ? runner::default_out_dir(o.file) : std::filesystem::path(o.out_dir);
  try {
    // Before any work, as `run` does: a folder that cannot take the runs would be found late.
    if (o.emit.empty() || !o.out_dir.empty()) runner::check_output_folder(out, "--out");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }
  try {
    if (!o.emit.empty()) return emit(o, spec, plan);
    runner::SweepRunOptions ro;
    ro.threads = resolve_threads(o.threads);
    ro.shard = shard;
    ro.progress = sweep_progress_line(progress_mode(o.progress, o.quiet));
    const auto s = runner::run_sweep_scenarios(plan, scenarios, out, ro);
    std::printf("sweep %s: %zu runs, %zu in shard %zu/%zu, %zu already finished; ran %zu in %.1f s on %d threads",
                spec.name.c_str(), plan.runs.size(), s.in_shard, shard.index, shard.count, s.skipped, s.ran, s.wall_s,
                ro.threads);
    if (s.ran > 0 && s.wall_s > 0)
      std::printf(" (%.0f runs/h, %.3g M %s steps/s)", static_cast<double>(s.ran) * 3600.0 / s.wall_s,
                  static_cast<double>(s.env_steps) / s.wall_s / 1e6, s.steps_noun);
    std::printf("\n");
    if (shard.count == 1) {
      write_tables({out}, out);
      std::printf("wrote %s/results.csv and report.md\n", out.string().c_str());
    } else {
      std::printf("when every shard is done: %s\n", runner::merge_hint("satsim merge", out, shard).c_str());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    return out_of_memory("satsim sweep: " + o.file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satsim sweep: %s\n", one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitOk;
}

int merge_command(const MergeOptions& o) {
  try {
    std::vector<std::filesystem::path> dirs(o.dirs.begin(), o.dirs.end());
    const std::filesystem::path out = o.out_dir.empty() ? dirs.front() : std::filesystem::path(o.out_dir);
    runner::check_output_folder(out, o.out_dir.empty() ? "dirs" : "--out");  // before the shards are read
    write_tables(dirs, out);
    std::printf("wrote %s/results.csv and report.md\n", out.string().c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    return out_of_memory("satsim merge");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satsim merge: %s\n", one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace satsim::app
