#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <thread>

#include "app/commands.h"
#include "app/progress_line.h"
#include "config/scenario.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/stop_request.h"
#include "runner/check/validate_file.h"
#include "runner/checkpoint/file.h"
#include "runner/following/checkpoint.h"
#include "runner/following/experiment.h"
#include "runner/following/outputs.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/converged_to.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/pictures.h"
#include "runner/output/output_set.h"
#include "runner/output/run_folder.h"
#include "runner/sweep/file.h"
#include "runner/sweep/following_runs.h"
#include "runner/sweep/plan.h"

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

// Learners of a gridworld run on stderr (app/progress_line.h), the ETA weighted by the
// measured cost of each algorithm.
std::function<void(std::size_t, std::size_t)> learner_progress(ProgressMode mode, std::size_t algorithms) {
  auto line = std::make_shared<ProgressLine>(ProgressLine::on_stderr(mode));
  if (!line->enabled() || algorithms == 0) return {};
  auto eta = std::make_shared<std::optional<LearnerEta>>();
  const auto origin = std::chrono::steady_clock::now();
  return [line, eta, algorithms, origin](std::size_t done, std::size_t total) {
    const std::size_t per = total / algorithms;
    if (!*eta) eta->emplace(algorithms, per);
    // Algorithms train one after another: done = a * per + (a's finished learners); a
    // finished algorithm is reported as itself (per of per), not as the next one at 0.
    const std::size_t a = done == 0 || per == 0 ? 0 : (done - 1) / per;
    (*eta)->observe(a, done - a * per,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count());
    line->show(done, total, "learners", (*eta)->eta());
  };
}

std::function<void(std::size_t, std::size_t)> subject_progress(ProgressMode mode) {
  auto line = std::make_shared<ProgressLine>(ProgressLine::on_stderr(mode));
  if (!line->enabled()) return {};
  return [line](std::size_t done, std::size_t total) { line->show(done, total, "subjects tested"); };
}

void run_grid(const config::GridScenario& grid, const RunOptions& options, const std::filesystem::path& out_dir,
              const std::string& origin, const runner::CheckpointFile* resume) {
  runner::ExperimentOptions eo;
  eo.threads = resolve_threads(options.threads);
  eo.progress = learner_progress(progress_mode(options.progress, options.quiet), grid.algorithms.size());
  eo.checkpoint_out = out_dir;
  eo.checkpoint_every_s = grid.checkpoint_every_s;
  runner::GridCheckpoint state;
  if (resume != nullptr) {
    state = runner::decode_grid_checkpoint(resume->payload, runner::checkpoint_state_path(out_dir).string(),
                                           runner::grid_checkpoint_shape(grid));
    eo.resume = &state;
  }
  if ((grid.pictures && grid.tables != config::TableOutput::None) || grid.figures)
    runner::check_picture_renderer();  // fail now, not after the whole training run
  const auto results = runner::run_grid_experiment(grid, eo);
  runner::OutputSet files = runner::gridworld_outputs(grid, results);
  files.add(runner::kOriginFile, origin + "\n");
  runner::replace_folder(out_dir, files);
  for (const auto& r : results)
    std::printf("%-18s steady path %.1f  collisions %.3f  %s  (%.1f s)\n",
                std::string(learner::algorithm_name(r.algorithm)).c_str(), r.steady_path_length,
                r.steady_collisions, runner::convergence_text(r).c_str(), r.wall_seconds);
}

void run_following(const config::FollowingScenario& s, const RunOptions& options,
                   const std::filesystem::path& out_dir, const std::string& origin,
                   const runner::CheckpointFile* resume) {
  runner::FollowingOptions fo;
  fo.threads = resolve_threads(options.threads);
  fo.progress = subject_progress(progress_mode(options.progress, options.quiet));
  fo.checkpoint_out = out_dir;
  fo.checkpoint_every_s = s.output.checkpoint_every_s;
  runner::FollowingCheckpoint state;
  if (resume != nullptr) {
    state = runner::decode_following_checkpoint(resume->payload, runner::checkpoint_state_path(out_dir).string(), s,
                                                out_dir);
    fo.resume = &state;
  }
  const runner::FollowingResult r = runner::run_following(s, fo);
  runner::OutputSet files = runner::following_outputs(s, r);
  files.add(runner::kOriginFile, origin + "\n");
  runner::replace_folder(out_dir, files);
  if (r.training)
    std::printf("trained %.0f s on driver 0: %llu decisions, %llu collisions, policy applies force in %zu of 81 "
                "states\n",
                r.training->metrics.duration_s, static_cast<unsigned long long>(r.training->decisions),
                static_cast<unsigned long long>(r.training->metrics.collisions),
                static_cast<std::size_t>(r.policy.states_not_choosing(runner::kNoForce)));
  if (!r.subjects.empty()) {
    double hd = 0, pd = 0, hn = 0, pn = 0;
    int better = 0;
    for (const auto& sr : r.subjects) {
      hd += static_cast<double>(sr.haptic.danger_steps);
      pd += static_cast<double>(sr.passive.danger_steps);
      hn += static_cast<double>(sr.haptic.steps);
      pn += static_cast<double>(sr.passive.steps);
      better += sr.haptic.danger_fraction < sr.passive.danger_fraction ? 1 : 0;
    }
    const double h = hn > 0 ? hd / hn : 0, p = pn > 0 ? pd / pn : 0;
    std::printf("imminent danger (headway < %.2g s): haptic %.4f, passive %.4f, reduction %.1f %% "
                "(Wilcoxon p = %.3g), %d of %zu subjects better\n",
                s.danger_headway_s, h, p, p > 0 ? 100.0 * (1.0 - h / p) : 0.0, r.wilcoxon.p_two_sided, better,
                r.subjects.size());
  }
  std::printf("wall %.1f s\n", r.wall_seconds);
}

const char* mode_name(const config::ScenarioSpec& spec) {
  return std::holds_alternative<config::GridScenario>(spec) ? "gridworld" : "car_following";
}

// "12 of 120 learners finished, 2 saved mid-way" or "training saved, 5 of 12 subjects finished".
std::string checkpoint_contents(const config::ScenarioSpec& spec, const std::filesystem::path& out_dir) {
  const runner::CheckpointFile f =
      runner::read_checkpoint_for(out_dir, mode_name(spec), runner::scenario_hash(spec));
  const std::string file = runner::checkpoint_state_path(out_dir).string();
  if (const auto* grid = std::get_if<config::GridScenario>(&spec)) {
    const runner::GridCheckpointShape shape = runner::grid_checkpoint_shape(*grid);
    const std::size_t learners = shape.learners;
    const auto n = runner::count_learners(runner::decode_grid_checkpoint(f.payload, file, shape));
    return std::to_string(n.finished) + " of " + std::to_string(learners * grid->algorithms.size()) +
           " learners finished, " + std::to_string(n.in_progress) + " saved mid-way; no output written yet";
  }
  const auto& s = std::get<config::FollowingScenario>(spec);
  const runner::FollowingCheckpoint c = runner::decode_following_checkpoint(f.payload, file, s, out_dir);
  return runner::describe_following_checkpoint(c, s);
}

// A run that cannot continue: its checkpoint goes, and so does the folder if this run
// made it (outputs are only written at the end, so it holds nothing else).
void abandon_run(const std::filesystem::path& out_dir, bool out_existed) {
  runner::remove_checkpoint(out_dir);
  std::error_code ec;
  if (!out_existed) std::filesystem::remove(out_dir, ec);  // only when empty
}

// The files a run reads that a folder replaced whole must not hold.
std::vector<std::filesystem::path> run_inputs(const std::string& file, const config::ScenarioSpec& spec) {
  std::vector<std::filesystem::path> inputs{file};
  if (const auto* f = std::get_if<config::FollowingScenario>(&spec))
    if (!f->phases.policy_file.empty()) inputs.emplace_back(f->phases.policy_file);
  return inputs;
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
      if (!options.out_dir.empty() && fs::weakly_canonical(options.out_dir) != fs::weakly_canonical(out_dir))
        throw InputError({"<command line>", 0, 0}, "--out",
                         "a resumed run writes into the folder it continues: leave --out out or give " +
                             options.resume_dir);
      if (file.empty()) {
        file = runner::checkpoint_scenario_path(out_dir).string();
        if (!fs::is_regular_file(file))
          throw InputError({file, 0, 0}, "--resume", "no checkpoint here (was a run interrupted into this folder?)");
      }
    } else if (file.empty()) {
      throw InputError({"<command line>", 0, 0}, "file", "a scenario file (or --resume DIR) is required");
    }
    loaded = config::load_scenario(file, parse_overrides(options.overrides, options.seed));
    if (!resuming)
      out_dir = options.out_dir.empty() ? runner::default_out_dir(file) : fs::path(options.out_dir);
    const std::string flag = resuming && options.out_dir.empty() ? "--resume" : "--out";
    if (resuming) {
      resume = runner::read_checkpoint_for(out_dir, mode_name(loaded.spec), runner::scenario_hash(loaded.spec));
      runner::remove_stale_temporaries(out_dir);  // of a killed run: what they held is in no checkpoint
      const std::optional<std::string> recorded = runner::recorded_origin(out_dir);
      origin = recorded && !recorded->empty() ? *recorded : runner::run_origin(options.file.empty() ? file : options.file);
    } else {
      origin = runner::run_origin(file);
    }
    // Before any work: a folder that cannot take the outputs would be found only at the end.
    runner::check_output_folder(out_dir, flag);
    if (!resuming) runner::check_run_folder(out_dir, origin, run_inputs(file, loaded.spec), options.force, flag);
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
    const runner::CheckpointFile* from = resume ? &*resume : nullptr;
    if (const auto* grid = std::get_if<config::GridScenario>(&loaded.spec))
      run_grid(*grid, options, out_dir, origin, from);
    else
      run_following(std::get<config::FollowingScenario>(loaded.spec), options, out_dir, origin, from);
    std::printf("wrote %s\n", out_dir.string().c_str());
  } catch (const StopRequested& stop) {
    std::string saved;
    try {
      saved = checkpoint_contents(loaded.spec, out_dir);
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
