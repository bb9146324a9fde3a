// `satsim bench paper`: the paper's Section 4 at a chosen scale, as sweeps
// (runner/paper/sweeps.h): the shipped sweep files scenarios/sweeps/bench_paper_4_*.toml
// with the scale applied, run resumably on all cores, or one shard of them
// (`--shard I/N`), or as a Slurm job array / GNU parallel line (`--emit`); the report
// sets our numbers beside the paper's and is built from the runs' files, so
// `--from DIR` after the shards gives the same bytes as one process.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "app/commands.h"
#include "app/data_dir.h"
#include "app/sweep_progress.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/mode_dispatch.h"
#include "runner/output/output_set.h"
#include "runner/paper/report.h"
#include "runner/paper/sweeps.h"
#include "runner/sweep/emit.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/merge_hint.h"
#include "runner/sweep/plan.h"

namespace satsim::app {
namespace {

constexpr const char* kDefaultOut = "out/bench-paper";


[[noreturn]] void flag_error(const std::string& flag, const std::string& message) {
  throw InputError({"<command line>", 0, 0}, flag, message);
}

runner::PaperScale scale_of(const BenchPaperOptions& o) {
  runner::PaperScale s;
  if (o.learners > 0) s.learners = o.learners;
  if (o.epochs > 0) s.epochs = o.epochs;
  if (!o.sections.empty()) s.sections = runner::canonical_sections(o.sections);
  return s;
}

// The command line that runs one shard of this scale, after the executable.
std::string shard_command(const runner::PaperScale& s, const std::string& data_dir) {
  std::string c = "bench paper --learners " + std::to_string(s.learners) + " --epochs " + std::to_string(s.epochs) +
                  " --sections";
  for (const auto& section : s.sections) c += " " + section;
  if (!data_dir.empty())  // the tasks read the same sweep files
    c += " --data-dir " + runner::shell_quote(std::filesystem::absolute(data_dir).lexically_normal().string());
  return c + " --quiet";
}

struct Prepared {
  std::vector<runner::PaperSweep> sweeps;
  std::vector<runner::SweepPlan> plans;
  std::vector<std::vector<config::GridScenario>> scenarios;
  std::size_t runs = 0;
};

Prepared prepare(const runner::PaperScale& scale, const std::string& data_dir) {
  Prepared p;
  p.sweeps = runner::paper_sweeps(scale, scenario_data_dir(data_dir) / "sweeps");
  for (const auto& s : p.sweeps) {
    p.plans.push_back(runner::expand_sweep(s.spec));
    p.scenarios.push_back(runner::load_gridworld_sweep_scenarios(s.spec, p.plans.back()));
    p.runs += p.plans.back().runs.size();
  }
  return p;
}

int emit(const BenchPaperOptions& o, const runner::PaperScale& scale, const Prepared& p,
         const std::filesystem::path& out) {
  runner::EmitOptions e;
  e.satsim = self_executable();
  e.out_dir = std::filesystem::absolute(out).lexically_normal().string();
  e.job_name = "satsim-bench-paper";
  e.shard_command = shard_command(scale, o.data_dir);
  e.finish_command = "bench paper --from " + runner::shell_quote(e.out_dir);
  e.shards = o.shards > 0 ? o.shards : p.runs;  // one run a task: the longest run bounds the time
  e.partition = o.partition;
  e.time = o.time;
  e.cpus = o.cpus;
  e.jobs = o.jobs;
  const bool slurm = o.emit == "slurm";
  const auto file = std::filesystem::path(e.out_dir) / (slurm ? "bench_paper.slurm" : "bench_paper_parallel.sh");
  std::filesystem::create_directories(e.out_dir);
  write_file_atomic(file,
                    slurm ? runner::slurm_script(e, p.runs) : runner::parallel_script(e, p.runs));
  if (!slurm)
    std::filesystem::permissions(file, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  std::printf("wrote %s (%zu runs in %zu shards)\n%s %s, then when every task is done: %s %s\n", file.string().c_str(),
              p.runs, runner::emit_shards(e, p.runs), slurm ? "submit: sbatch" : "run:", file.string().c_str(),
              runner::shell_quote(e.satsim).c_str(), e.finish_command.c_str());
  return kExitOk;
}

// Runs the shard's unfinished runs into `out`; returns whether the report can be made.
bool run(const BenchPaperOptions& o, const runner::PaperScale& scale, const Prepared& p,
         const std::filesystem::path& out, const runner::Shard& shard) {
  std::filesystem::create_directories(out);
  write_file_atomic(out / "bench_paper.toml", runner::paper_scale_toml(scale));
  std::vector<runner::SweepPart> parts;
  for (std::size_t i = 0; i < p.sweeps.size(); ++i)
    parts.push_back({&p.plans[i], &p.scenarios[i], out / p.sweeps[i].folder});
  runner::SweepRunOptions ro;
  ro.threads = resolve_threads(o.threads);
  ro.shard = shard;
  ro.progress = sweep_progress_line(progress_mode(o.progress, o.quiet));
  const auto s = runner::run_sweeps(parts, ro);
  std::printf("bench paper: %zu runs, %zu in shard %zu/%zu, %zu already finished; ran %zu in %.1f s on %d threads",
              p.runs, s.in_shard, shard.index, shard.count, s.skipped, s.ran, s.wall_s, ro.threads);
  if (s.ran > 0 && s.wall_s > 0)
    std::printf(" (%.3g M env steps/s)", static_cast<double>(s.env_steps) / s.wall_s / 1e6);
  std::printf("\n");
  return shard.count == 1;
}

// The sweeps' own tables (results.csv, report.md with intervals and paired differences)
// and the bench's report, from the runs' files in `dirs`.
// `sections`: only those of the folders' (empty: all of them).
void report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out, bool print,
            const std::vector<std::string>& sections = {}) {
  const runner::PaperResults results = runner::read_paper_results(dirs, sections);
  const runner::PaperScale& scale = results.scale;
  const std::pair<const char*, bool> parts[] = {{"sweep-4.2", scale.wants("4.2") || scale.wants("4.4")},
                                                {"sweep-4.3", scale.wants("4.3")},
                                                {"sweep-maps", scale.wants("maps")}};
  for (const auto& [folder, wanted] : parts) {
    if (!wanted) continue;  // a folder of another scale, left alone
    std::vector<std::filesystem::path> part;
    for (const auto& d : dirs) part.push_back(d / folder);
    const auto tables = runner::merge_sweep(part);
    runner::OutputSet files;
    files.add("results.csv", tables.results_csv);
    files.add("report.md", tables.report_md);
    for (const auto& [name, png] : tables.figures) files.add(name, png);
    files.write_to(out / folder);
  }
  if (dirs.front() != out) {
    runner::OutputSet scale_file;
    scale_file.add("bench_paper.toml", runner::paper_scale_toml(scale));
    scale_file.write_to(out);
  }
  const std::string md = runner::write_paper_report(results, out);
  if (print) std::printf("%s", md.c_str());
  std::printf("wrote %s/report.md\n", out.string().c_str());
}

}  // namespace

int bench_paper_command(const BenchPaperOptions& o) {
  try {
    if (!o.from.empty()) {
      if (o.learners > 0 || o.epochs > 0 || !o.shard.empty() || !o.emit.empty())
        flag_error("--from", "reports a finished folder at its own scale (its bench_paper.toml); give no --learners, "
                             "--epochs, --shard or --emit (--sections picks some of its sections)");
      const std::vector<std::filesystem::path> dirs(o.from.begin(), o.from.end());
      if (!o.out_dir.empty()) runner::check_output_folder(o.out_dir, "--out");  // before the folders are read
      report(dirs, o.out_dir.empty() ? dirs.front() : std::filesystem::path(o.out_dir), !o.quiet, o.sections);
      return kExitOk;
    }
    const runner::PaperScale scale = scale_of(o);
    const std::filesystem::path out = std::filesystem::path(o.out_dir.empty() ? kDefaultOut : o.out_dir);
    runner::check_output_folder(out, "--out");  // before any work, as `run` does
    runner::Shard shard;
    if (!o.shard.empty()) shard = runner::parse_shard(o.shard);
    if (!o.emit.empty() && !o.shard.empty()) flag_error("--emit", "writes the script of every shard; drop --shard");
    const Prepared p = prepare(scale, o.data_dir);
    if (!o.emit.empty()) return emit(o, scale, p, out);
    if (!run(o, scale, p, out, shard)) {
      std::printf("when every shard is done: %s\n",
                  runner::merge_hint("satsim bench paper --from", out, shard).c_str());
      return kExitOk;
    }
    report({out}, out, !o.quiet);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satsim bench paper: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace satsim::app
