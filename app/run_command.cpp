#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <thread>

#include "app/commands.h"
#include "app/progress_line.h"
#include "config/scenario.h"
#include "core/file_lookup.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/stop_request.h"
#include "runner/check/validate_file.h"
#include "runner/checkpoint/file.h"
#include "runner/mode_dispatch.h"
#include "runner/output/run_folder.h"

namespace satsim::app {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

int out_of_memory(const std::string& context) {
  std::fprintf(stderr, "%s: out of memory (std::bad_alloc)\n", one_line(context).c_str());
  return kExitFailure;
}

namespace {

std::vector<config::Override> parse_overrides(const std::vector<std::string>& texts,
                                              const std::optional<std::uint64_t>& seed) {
  std::vector<config::Override> out;
  for (const auto& t : texts) out.push_back(config::parse_override(t));
  if (seed) out.push_back({"seed", std::to_string(*seed)});
  return out;
}

// A run's progress on stderr (app/progress_line.h), with the mode's ETA where it has one.
std::function<void(const runner::RunProgress&)> run_progress(ProgressMode mode, const std::string& noun) {
  auto line = std::make_shared<ProgressLine>(ProgressLine::on_stderr(mode));
  if (!line->enabled()) return {};
  return [line, noun](const runner::RunProgress& p) { line->show(p.done, p.total, noun, p.eta_s); };
}

// A run that cannot continue: its checkpoint goes, and so does the folder if this run
// made it (outputs are only written at the end, so it holds nothing else).
void abandon_run(const std::filesystem::path& out_dir, bool out_existed) {
  runner::remove_checkpoint(out_dir);
  std::error_code ec;
  if (!out_existed) std::filesystem::remove(out_dir, ec);  // only when empty
}

}  // namespace

int run_command(const RunOptions& options) {
  namespace fs = std::filesystem;
  const bool resuming = !options.resume_dir.empty();
  fs::path out_dir;
  std::string file = options.file;
  std::string origin;  // the scenario file the outputs record (runner/output/run_folder.h)
  config::LoadedScenario loaded;
  std::optional<runner::CheckpointFile> resume;
  try {
    if (resuming) {
      out_dir = options.resume_dir;
      if (!options.out_dir.empty() && runner::resolved_path(options.out_dir) != runner::resolved_path(out_dir))
        throw InputError({"<command line>", 0, 0}, "--out",
                         "a resumed run writes into the folder it continues: leave --out out or give " +
                             options.resume_dir);
      if (file.empty()) {
        file = runner::checkpoint_scenario_path(out_dir).string();
        if (const std::string problem =
                regular_file_problem(file, "no checkpoint here (was a run interrupted into this folder?)");
            !problem.empty())
          throw InputError({file, 0, 0}, "--resume", problem);
      }
    } else if (file.empty()) {
      throw InputError({"<command line>", 0, 0}, "file", "a scenario file (or --resume DIR) is required");
    }
    loaded = config::load_scenario(file, parse_overrides(options.overrides, options.seed));
    if (!resuming)
      out_dir = options.out_dir.empty() ? runner::default_out_dir(file) : fs::path(options.out_dir);
    const std::string flag = resuming && options.out_dir.empty() ? "--resume" : "--out";
    if (resuming) {
      resume = runner::read_checkpoint_for(out_dir, runner::mode_name(loaded.spec), runner::scenario_hash(loaded.spec));
      runner::remove_stale_temporaries(out_dir);  // of a killed run: what they held is in no checkpoint
      const std::optional<std::string> recorded = runner::recorded_origin(out_dir);
      origin = recorded && !recorded->empty() ? *recorded : runner::run_origin(options.file.empty() ? file : options.file);
    } else {
      origin = runner::run_origin(file);
    }
    // Before any work: a folder that cannot take the outputs would be found only at the end.
    runner::check_output_folder(out_dir, flag);
    if (!resuming) runner::check_run_folder(out_dir, origin, runner::run_inputs(file, loaded.spec), options.force, flag);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }
  if (!resuming && fs::exists(runner::checkpoint_state_path(out_dir)))
    std::fprintf(stderr, "satsim run: note: %s holds the checkpoint of an interrupted run; this run replaces it "
                         "(satsim run --resume %s continues it instead)\n",
                 runner::checkpoint_dir(out_dir).string().c_str(), out_dir.string().c_str());
  const bool out_existed = fs::exists(out_dir);
  try {
    if (!resuming) {
      runner::remove_checkpoint(out_dir);  // another run's: this one replaces it
      runner::write_checkpoint_origin(out_dir, origin);  // what --resume of this run records
    }
    runner::RunRequest request;
    request.threads = resolve_threads(options.threads);
    request.out_dir = out_dir;
    request.origin = origin;
    request.resume = resume ? &*resume : nullptr;
    request.progress = run_progress(progress_mode(options.progress, options.quiet), runner::run_progress_noun(loaded.spec));
    std::fputs(runner::run_scenario(loaded.spec, request).c_str(), stdout);
    std::printf("wrote %s\n", out_dir.string().c_str());
  } catch (const StopRequested& stop) {
    std::string saved;
    try {
      saved = runner::describe_checkpoint(loaded.spec, out_dir);
    } catch (const std::exception& e) {
      saved = std::string("the checkpoint could not be read back: ") + e.what();
    }
    std::fprintf(stderr, "satsim run: stopped by %s: %s; checkpoint in %s; continue with: satsim run --resume %s\n",
                 signal_name(stop.signal).c_str(), saved.c_str(), runner::checkpoint_dir(out_dir).string().c_str(),
                 out_dir.string().c_str());
    return stop_exit_code(stop.signal);
  } catch (const InputError& e) {
    abandon_run(out_dir, out_existed);
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    if (!fs::exists(runner::checkpoint_state_path(out_dir))) abandon_run(out_dir, out_existed);  // nothing to resume
    return out_of_memory("satsim run: " + file);
  } catch (const NumericalError& e) {
    abandon_run(out_dir, out_existed);
    std::fprintf(stderr, "satsim run: %s: %s\n", one_line(file).c_str(), one_line(e.what()).c_str());
    return kExitFailure;
  } catch (const std::exception& e) {
    if (!fs::exists(runner::checkpoint_state_path(out_dir))) abandon_run(out_dir, out_existed);  // nothing to resume
    std::fprintf(stderr, "satsim run: %s: %s\n", one_line(file).c_str(), one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitOk;
}

int validate_command(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  int status = kExitOk;
  for (const auto& f : files) {
    try {
      if (const std::optional<std::size_t> runs = runner::validate_file(f, parse_overrides(overrides, std::nullopt)))
        std::printf("%s: ok (a sweep of %zu runs)\n", f.c_str(), *runs);
      else
        std::printf("%s: ok\n", f.c_str());
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      status = kExitBadInput;
    } catch (const std::bad_alloc&) {
      status = out_of_memory("satsim validate: " + f);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", one_line(f).c_str(), one_line(e.what()).c_str());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace satsim::app
