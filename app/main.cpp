// satsim: the one command-line tool. Subcommands live in their own files; this file
// only wires flags to them (CLI11 is slow to compile, so it stays in one .cpp).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "config/toml_reader.h"
#include "core/did_you_mean.h"
#include "core/stop_request.h"
#include "satsim/version.h"

namespace {

std::string absolute_path(const std::string& p) {
  return std::filesystem::absolute(std::filesystem::path(p)).lexically_normal().string();
}

// A seed from the command line: decimal digits only, and like the scenario's `seed` a TOML
// integer, so at most 2^63 - 1.
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw satsim::InputError({"<command line>", 0, 0}, "--seed",
                             "must be a non-negative integer, got " + satsim::config::toml_basic_string(text));
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || v > kMax)
    throw satsim::InputError({"<command line>", 0, 0}, "--seed",
                             "must be in [0, " + std::to_string(kMax) + "], got " + text);
  return v;
}

// One help text for the three subcommands that take --progress (app/progress_line.h).
constexpr const char* kProgressHelp =
    "Progress on stderr: auto (a terminal only), always (a log: a line at most every 10 s), never";

// CLI11 reads integers in C's bases ("0x2" is 2, "0o7" 7) and takes "-0"; a count on
// our command line is plain decimal digits. Added after the Range check, so that "-1"
// still says what the range is.
const CLI::Validator kDecimal(
    [](std::string& text) -> std::string {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return "must be a decimal integer, got " + satsim::config::toml_basic_string(text);
      return "";
    },
    "");

// A path flag given as '' would silently mean its default (or the current folder).
const CLI::Validator kNonEmpty(
    [](std::string& text) -> std::string { return text.empty() ? std::string("must not be empty") : std::string(); },
    "");

// A number of seconds: CLI11 takes "nan" and "inf", which no interval is.
const CLI::Validator kFiniteSeconds(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
        return "must be a finite number of seconds, got " + satsim::config::toml_basic_string(text);
      return "";
    },
    "");

// A subcommand that is not one ("satsim rum"): one line with the nearest name, before
// CLI11 would call it an unexpected argument. Returns the message, or "" when all are known.
std::string unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return "";
    const auto subs = level->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) return "";
    std::vector<std::string> names;
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : subs) {
      names.push_back(sub->get_name());
      if (sub->get_name() == word) next = sub;
    }
    if (next == nullptr) {
      std::string path = "satsim";
      for (const CLI::App* up = level; up->get_parent() != nullptr; up = up->get_parent()) path += " " + up->get_name();
      return path + ": unknown subcommand '" + word + "'" + satsim::did_you_mean(word, names) + " (see " + path +
             " --help)";
    }
    level = next;
  }
  return "";
}

// Every subcommand under `app`, depth first ("run", ..., "bench", "bench paper").
void each_subcommand(const CLI::App& app, const std::string& prefix,
                     const std::function<void(const std::string&, const CLI::App&)>& visit) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string name = prefix.empty() ? sub->get_name() : prefix + " " + sub->get_name();
    visit(name, *sub);
    each_subcommand(*sub, name, visit);
  }
}

// `satsim completion bash`: completes subcommands and each one's flags from the CLI
// definition itself, and file names elsewhere.
std::string bash_completion(const CLI::App& app) {
  std::string top, cases;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) top += sub->get_name() + " ";
  each_subcommand(app, "", [&](const std::string& name, const CLI::App& sub) {
    std::string words;
    for (const CLI::App* s : sub.get_subcommands([](const CLI::App*) { return true; })) words += s->get_name() + " ";
    for (const CLI::Option* o : sub.get_options())
      for (const std::string& n : o->get_lnames()) words += "--" + n + " ";
    cases += "    \"" + name + "\") words=\"" + words + "--help\" ;;\n";
  });
  return "# bash completion for satsim, generated by `satsim completion bash` from its command line.\n"
         "# Install: satsim completion bash > /etc/bash_completion.d/satsim (or source it from ~/.bashrc).\n"
         "_satsim() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} path=\"\" words i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    [[ ${COMP_WORDS[i]} == -* ]] && break\n"
         "    case \"${path:+$path }${COMP_WORDS[i]}\" in\n"
         "      " + [&] {
           std::string all;
           each_subcommand(app, "", [&](const std::string& name, const CLI::App&) { all += (all.empty() ? "\"" : "|\"") + name + "\""; });
           return all;
         }() + ") path=\"${path:+$path }${COMP_WORDS[i]}\" ;;\n"
         "      *) break ;;\n"
         "    esac\n"
         "  done\n"
         "  case \"$path\" in\n"
         "    \"\") words=\"" + top + "completion man --help --version\" ;;\n" + cases +
         "  esac\n"
         "  if [[ $cur == -* || ( -z $path && $COMP_CWORD -eq 1 ) || $path == bench ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -F _satsim satsim\n";
}

// Text as roff: backslashes escaped, a leading '.' or '\'' kept from being a request.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

// `satsim man`: docs/satsim.1, the manual page made from every subcommand's --help
// (tests/app/help_cli_test.sh checks the shipped page is this text).
std::string man_page(const CLI::App& app) {
  std::string page = ".\\\" Generated by `satsim man` from satsim's --help; do not edit: build/app/satsim man > docs/satsim.1\n"
                     ".TH SATSIM 1 \"\" \"satsim " + std::string(satsim::kVersion) + "\" \"User Commands\"\n"
                     ".SH NAME\nsatsim \\- " + roff(app.get_description().substr(std::string("satsim: ").size())) +
                     "\n.SH SYNOPSIS\n.B satsim\n.I SUBCOMMAND\n[\\fIOPTIONS\\fR]\n.SH DESCRIPTION\n.nf\n" +
                     roff(app.get_formatter()->make_help(&app, "satsim", CLI::AppFormatMode::Normal)) + ".fi\n.SH SUBCOMMANDS\n";
  each_subcommand(app, "", [&](const std::string& name, const CLI::App& sub) {
    page += ".SS satsim " + roff(name) + "\n.nf\n" + roff(sub.get_formatter()->make_help(&sub, "satsim " + name, CLI::AppFormatMode::Normal)) + ".fi\n";
  });
  page += ".SH FILES\nScenario keys: scenarios/README.md; sweeps: docs/SWEEPS.md; outputs: README.md.\n"
          ".SH EXIT STATUS\n0 success, 1 a failure while running, 2 bad input (one line naming the file, line, key or "
          "flag), 128 + N stopped by signal N.\n";
  return page;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace satsim::app;
  CLI::App app{"satsim: satisficing Q-learning for haptic driver support, and the paper's gridworlds", "satsim"};
  app.set_version_flag("--version", std::string("satsim ") + satsim::kVersion);
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // every flag's default in --help (subcommands inherit it)

  RunOptions run;
  std::string run_policy, run_phase;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario headless and write its outputs");
  run_cmd->add_option("file", run.file, "Scenario file (TOML); may be left out with --resume");
  run_cmd->add_option("--out", run.out_dir,
                      "Output folder, replaced whole at the end (default: out/<path below scenarios/ without .toml>, "
                      "or out/<file stem>)")
      ->check(kNonEmpty);
  run_cmd->add_flag("--force", run.force, "Replace an --out folder that holds another scenario's run");
  run_cmd->add_option("--threads", run.threads, "Worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024))->check(kDecimal);
  std::string run_seed;  // parsed below: CLI11 would read "-3" as 2^64 - 3
  CLI::Option* run_seed_option =
      run_cmd->add_option("--seed", run_seed, "Root seed, overriding the scenario's `seed`");
  run_cmd->add_option("--set", run.overrides, "Override a key: --set learner.gamma=0.99 (repeatable)");
  run_cmd->add_flag("--quiet", run.quiet, "No progress line (--progress never)");
  run_cmd->add_option("--progress", run.progress, kProgressHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  run_cmd->footer("Example: satsim run scenarios/default.toml --threads 4   # into out/default/\n"
                  "         satsim run --resume out/default                 # after Ctrl-C\n");
  run_cmd->add_option("--resume", run.resume_dir,
                      "Continue the run interrupted into this output folder, from its checkpoint/ (no FILE: the "
                      "scenario saved there)")
      ->check(kNonEmpty);
  run_cmd->add_option("--policy", run_policy,
                      "car_following: test this saved table file instead of training (phases.policy)")
      ->check(kNonEmpty);
  run_cmd->add_option("--phase", run_phase, "car_following: train, test or all (phases.run)")
      ->check(CLI::IsMember({"train", "test", "all"}));

  std::vector<std::string> validate_files, validate_overrides;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Check scenario and sweep files without running them");
  validate_cmd->add_option("files", validate_files, "Scenario or sweep files")->required();
  validate_cmd->add_option("--set", validate_overrides, "Override a key, as for run (scenario files only)");
  validate_cmd->footer("Example: satsim validate scenarios/*.toml scenarios/sweeps/tiny.toml\n");

  CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand("check", "Run scenarios and check their [expectations]");
  check_cmd->add_option("files", check.files, "Scenario files")->required();
  check_cmd->add_option("--junit", check.junit, "Write a JUnit XML report here");
  check_cmd->add_flag("--update", check.update, "Rewrite the expected hashes after an intended change");
  check_cmd->add_option("--threads", check.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->check(kDecimal);
  check_cmd->add_flag("--quiet", check.quiet, "No line per scenario on stderr");
  check_cmd->footer("Example: satsim check tests/regression/*.toml --junit check.xml\n");

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "Draw snapshots and filmstrips of saved car-following logs");
  render_cmd->add_option("logs", render.logs, "Step logs (CSV, as a car-following run writes them)")->required();
  render_cmd->add_option("--out", render.out_dir, "Output folder (several logs: one sub-folder each)")
      ->required()
      ->check(kNonEmpty);
  render_cmd->add_option("--every", render.every_s, "Snapshot every S seconds, and at events (0 = events only)")
      ->check(kFiniteSeconds);
  render_cmd->add_option("--camera", render.camera, "chase, side or top")
      ->check(CLI::IsMember({"chase", "side", "top"}));
  render_cmd->add_option("--width", render.width_px, "Snapshot width in pixels")
      ->check(CLI::Range(16, 8192))
      ->check(kDecimal);
  render_cmd->add_option("--height", render.height_px, "Snapshot height in pixels")
      ->check(CLI::Range(16, 8192))
      ->check(kDecimal);
  render_cmd->footer("Example: satsim render out/following/default/logs/subject_01_haptic.csv --out pictures --every 2\n");

  CLI::App* bench_cmd = app.add_subcommand("bench", "Reproductions and benchmarks");
  bench_cmd->require_subcommand(1);
  bench_cmd->footer("Example: satsim bench paper --learners 20 --epochs 2000\n");
  BenchPaperOptions paper;
  CLI::App* paper_cmd = bench_cmd->add_subcommand("paper", "Reproduce the paper's Section 4 experiments");
  paper_cmd->add_option("--learners", paper.learners, "Learners per configuration (the paper: 1000)")
      ->check(CLI::Range(1, 1000000))->check(kDecimal);
  paper_cmd->add_option("--epochs", paper.epochs, "Learning epochs per learner")
      ->check(CLI::Range(100, 100000000))
      ->check(kDecimal);
  paper_cmd->add_option("--out", paper.out_dir, "Output folder (default: out/bench-paper)")->check(kNonEmpty);
  paper_cmd->add_option("--threads", paper.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->check(kDecimal);
  paper_cmd->add_option("--sections", paper.sections, "Which sections: 4.2 4.3 4.4 (the default) and maps (the corridor-world family); with --from, which of "
                        "the folder's to report (the others' runs need not be finished)")
      ->check(CLI::IsMember({"4.2", "4.3", "4.4", "maps"}));
  paper_cmd->add_option("--shard", paper.shard, "I/N: run only shard I of N, then report with --from");
  paper_cmd->add_option("--emit", paper.emit, "Write a cluster script into --out instead: slurm or parallel")
      ->check(CLI::IsMember({"slurm", "parallel"}));
  paper_cmd->add_option("--shards", paper.shards, "--emit: number of shards (default: one per run)")
      ->check(CLI::Range(1, 1000000))->check(kDecimal);
  paper_cmd->add_option("--partition", paper.partition, "--emit slurm: partition (default: the cluster's)");
  paper_cmd->add_option("--time", paper.time, "--emit slurm: time limit per array task");
  paper_cmd->add_option("--cpus", paper.cpus, "--emit slurm: CPUs per array task")
      ->check(CLI::Range(1, 1024))->check(kDecimal);
  paper_cmd->add_option("--jobs", paper.jobs, "--emit parallel: shards at once (default: one per core)")
      ->check(CLI::Range(1, 1024))->check(kDecimal);
  paper_cmd->add_option("--from", paper.from, "Report from finished bench folders (one, or one per shard)");
  paper_cmd->add_option("--data-dir", paper.data_dir,
                        "Folder holding the shipped scenarios/ (default: $SATSIM_DATA_DIR, else <prefix>/share/satsim "
                        "beside the executable, else ./)")
      ->check(kNonEmpty);
  paper_cmd->add_flag("--quiet", paper.quiet, "No progress line, no report on stdout");
  paper_cmd->add_option("--progress", paper.progress, kProgressHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  paper_cmd->footer("Example: satsim bench paper --learners 20 --epochs 2000 --out out/paper-small\n"
                    "         satsim bench paper --emit slurm --out /scratch/paper   # then sbatch the script\n");

  SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Run a sweep file's grid of runs (resumable, shardable)");
  sweep_cmd->add_option("file", sweep.file, "Sweep file (TOML, docs/SWEEPS.md)")->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "Output folder (default: out/<path below scenarios/ without .toml>, as for run); with --emit: write the script there")
      ->check(kNonEmpty);
  sweep_cmd->add_option("--threads", sweep.threads, "Worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024))->check(kDecimal);
  sweep_cmd->add_option("--shard", sweep.shard, "I/N: run only the runs with index % N == I");
  sweep_cmd->add_option("--emit", sweep.emit, "Print a cluster script instead: slurm or parallel")
      ->check(CLI::IsMember({"slurm", "parallel"}));
  sweep_cmd->add_option("--shards", sweep.shards, "--emit: number of shards (default: one per run, at most 32)")
      ->check(CLI::Range(1, 1000000))->check(kDecimal);
  sweep_cmd->add_option("--partition", sweep.partition, "--emit slurm: partition (default: the cluster's)");
  sweep_cmd->add_option("--time", sweep.time, "--emit slurm: time limit per array task");
  sweep_cmd->add_option("--cpus", sweep.cpus, "--emit slurm: CPUs per array task")
      ->check(CLI::Range(1, 1024))
      ->check(kDecimal);
  sweep_cmd->add_option("--jobs", sweep.jobs, "--emit parallel: shards at once (default: one per core)")
      ->check(CLI::Range(1, 1024))->check(kDecimal);
  sweep_cmd->add_flag("--quiet", sweep.quiet, "No progress line (--progress never)");
  sweep_cmd->add_option("--progress", sweep.progress, kProgressHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  sweep_cmd->footer("Example: satsim sweep scenarios/sweeps/tiny.toml --threads 2\n"
                    "         satsim sweep scenarios/sweeps/tiny.toml --out out/tiny_0 --shard 0/2   # then _1, then merge\n");

  MergeOptions merge;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Combine a sweep's shard outputs into results.csv and report.md");
  merge_cmd->add_option("dirs", merge.dirs, "Sweep output folders")->required();
  merge_cmd->add_option("--out", merge.out_dir, "Where to write (default: the first folder)")->check(kNonEmpty);
  merge_cmd->footer("Example: satsim merge out/tiny_0 out/tiny_1\n");

  std::string completion_shell;
  CLI::App* completion_cmd = app.add_subcommand("completion", "Print a shell completion script made from these flags");
  completion_cmd->add_option("shell", completion_shell, "The shell")->required()->check(CLI::IsMember({"bash"}));
  completion_cmd->footer("Example: satsim completion bash > /etc/bash_completion.d/satsim\n");
  CLI::App* man_cmd = app.add_subcommand("man", "Print the manual page (roff) made from every subcommand's --help");
  man_cmd->footer("Example: satsim man > docs/satsim.1; man -l docs/satsim.1\n");

  if (const std::string unknown = unknown_subcommand(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "%s\n", unknown.c_str());
    return kExitBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error, and the same exit code.
    std::fprintf(stderr, "satsim: %s (see satsim --help)\n", satsim::one_line(e.what()).c_str());
    return kExitBadInput;
  }

  auto run_subcommand = [&]() -> int {
    if (run_cmd->parsed()) {
      // --policy and --phase are the car-following keys phases.policy and phases.run, so the
      // effective scenario of the run records them and repeats it when run alone.
      if (!run_policy.empty()) run.overrides.push_back("phases.policy=" + satsim::config::toml_basic_string(absolute_path(run_policy)));
      if (!run_phase.empty()) run.overrides.push_back("phases.run=" + run_phase);
      if (run_seed_option->count() > 0) {  // --seed '' too: an empty seed is not "no seed"
        try {
          run.seed = parse_seed(run_seed);
        } catch (const satsim::InputError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          return kExitBadInput;
        }
      }
      return run_command(run);
    }
    if (validate_cmd->parsed()) return validate_command(validate_files, validate_overrides);
    if (check_cmd->parsed()) return check_command(check);
    if (render_cmd->parsed()) return render_command(render);
    if (paper_cmd->parsed()) return bench_paper_command(paper);
    if (sweep_cmd->parsed()) return sweep_command(sweep);
    if (merge_cmd->parsed()) return merge_command(merge);
    if (completion_cmd->parsed()) return std::printf("%s", bash_completion(app).c_str()) < 0 ? kExitFailure : kExitOk;
    if (man_cmd->parsed()) return std::printf("%s", man_page(app).c_str()) < 0 ? kExitFailure : kExitOk;
    return kExitBadInput;
  };
  // SIGINT / SIGTERM stop these cleanly (core/stop_request.h); a stop not reported by the
  // command itself ends here, with 128 + the signal.
  if (run_cmd->parsed() || check_cmd->parsed() || sweep_cmd->parsed() || paper_cmd->parsed())
    satsim::install_stop_handlers();
  try {
    return run_subcommand();
  } catch (const satsim::StopRequested& stop) {
    const bool keeps_runs = sweep_cmd->parsed() || paper_cmd->parsed();  // bench paper runs as sweeps
    std::fprintf(stderr, "satsim: stopped by %s; %s\n", satsim::signal_name(stop.signal).c_str(),
                 keeps_runs ? "finished runs are kept, the same command continues with the others"
                            : "nothing of the interrupted run was written");
    return satsim::stop_exit_code(stop.signal);
  } catch (const std::bad_alloc&) {  // anywhere a command did not report it itself
    return satsim::app::out_of_memory("satsim");
  } catch (const std::exception& e) {  // one line and exit 1, never std::terminate
    std::fprintf(stderr, "satsim: %s\n", satsim::one_line(e.what()).c_str());
    return kExitFailure;
  }
}
