#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/commands.h"
#include "config/scenario.h"
#include "core/input_error.h"
#include "runner/following_experiment.h"
#include "runner/following_outputs.h"
#include "runner/gridworld_experiment.h"
#include "runner/gridworld_outputs.h"
#include "runner/gridworld_pictures.h"

namespace satsim::app {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

namespace {

std::vector<config::Override> parse_overrides(const std::vector<std::string>& texts,
                                              const std::optional<std::uint64_t>& seed) {
  std::vector<config::Override> out;
  for (const auto& t : texts) out.push_back(config::parse_override(t));
  if (seed) out.push_back({"seed", std::to_string(*seed)});
  return out;
}

// A progress line on stderr, only when stderr is a terminal (logs stay clean).
std::function<void(std::size_t, std::size_t)> progress_line(bool quiet) {
  if (quiet || ::isatty(STDERR_FILENO) == 0) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start](std::size_t done, std::size_t total) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    std::fprintf(stderr, "\r  %zu/%zu learners  %5.1f%%  elapsed %.0fs  eta %.0fs   ", done, total,
                 100.0 * static_cast<double>(done) / static_cast<double>(total), elapsed, eta);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

std::function<void(std::size_t, std::size_t)> subject_progress(bool quiet) {
  if (quiet || ::isatty(STDERR_FILENO) == 0) return {};
  return [](std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\r  %zu/%zu subjects tested   ", done, total);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

void run_grid(const config::GridScenario& grid, const RunOptions& options, const std::filesystem::path& out_dir) {
  runner::ExperimentOptions eo;
  eo.threads = resolve_threads(options.threads);
  eo.progress = progress_line(options.quiet);
  if (grid.pictures && grid.tables != config::TableOutput::None)
    runner::check_picture_renderer();  // fail now, not after the whole training run
  const auto results = runner::run_grid_experiment(grid, eo);
  runner::gridworld_outputs(grid, results).write_to(out_dir);
  for (const auto& r : results)
    std::printf("%-18s steady path %.1f  collisions %.3f  reached %.2f  convergence epoch %s  (%.1f s)\n",
                std::string(learner::algorithm_name(r.algorithm)).c_str(), r.steady_path_length,
                r.steady_collisions, r.steady_reached_fraction,
                r.worlds_converged > 0 ? std::to_string(static_cast<long>(r.convergence_epoch_mean)).c_str()
                                       : "never",
                r.wall_seconds);
}

void run_following(const config::FollowingScenario& s, const RunOptions& options,
                   const std::filesystem::path& out_dir) {
  runner::FollowingOptions fo;
  fo.threads = resolve_threads(options.threads);
  fo.progress = subject_progress(options.quiet);
  const runner::FollowingResult r = runner::run_following(s, fo);
  runner::following_outputs(s, r).write_to(out_dir);
  if (r.training)
    std::printf("trained %.0f s on driver 0: %llu decisions, %llu collisions, policy applies force in %zu of 81 "
                "states\n",
                r.training->metrics.duration_s, static_cast<unsigned long long>(r.training->decisions),
                static_cast<unsigned long long>(r.training->metrics.collisions),
                static_cast<std::size_t>(std::count_if(r.policy.begin(), r.policy.end(), [](int a) { return a != 0; })));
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

}  // namespace

int run_command(const RunOptions& options) {
  config::LoadedScenario loaded;
  try {
    loaded = config::load_scenario(options.file, parse_overrides(options.overrides, options.seed));
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }
  const std::filesystem::path out_dir =
      options.out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(options.file).stem()
                              : std::filesystem::path(options.out_dir);
  try {
    if (const auto* grid = std::get_if<config::GridScenario>(&loaded.spec))
      run_grid(*grid, options, out_dir);
    else
      run_following(std::get<config::FollowingScenario>(loaded.spec), options, out_dir);
    std::printf("wrote %s\n", out_dir.string().c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satsim run: %s: %s\n", options.file.c_str(), e.what());
    return kExitFailure;
  }
  return kExitOk;
}

int validate_command(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  int status = kExitOk;
  for (const auto& f : files) {
    try {
      const auto loaded = config::load_scenario(f, parse_overrides(overrides, std::nullopt));
      if (const auto* grid = std::get_if<config::GridScenario>(&loaded.spec))
        (void)runner::build_worlds(*grid);  // random worlds must be drawable too
      else
        (void)runner::following_population(std::get<config::FollowingScenario>(loaded.spec));
      std::printf("%s: ok\n", f.c_str());
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      status = kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", f.c_str(), e.what());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace satsim::app
