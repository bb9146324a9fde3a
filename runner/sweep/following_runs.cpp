#include "runner/sweep/following_runs.h"

#include <atomic>
#include <chrono>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "core/number_text.h"
#include "runner/following/checkpoint.h"
#include "runner/following/outputs.h"
#include "runner/output/run_folder.h"
#include "runner/sweep/jobs.h"

namespace satsim::runner {

std::string following_sweep_metrics_header() {
  std::string out;
  for (const char* m : kFollowingSweepMetrics) (out += out.empty() ? "" : ",") += m;
  return out;
}

std::vector<config::FollowingScenario> load_following_sweep_scenarios(const SweepSpec& spec, const SweepPlan& plan) {
  return load_sweep_runs_as<config::FollowingScenario>(
      spec, plan, "is not a car-following scenario", [&](const config::FollowingScenario& s, const SweepRun& run) {
        try {
          (void)following_population(s);  // as satsim validate: the population must be drawable
        } catch (const std::invalid_argument& e) {  // draw_population's range checks, naming the key
          throw InputError({spec.file, 0, 0}, "", std::string(e.what()) + " (run " + run.id + ")");
        }
      });
}

std::string sweep_following_csv(const std::string& summary_json) {
  const auto j = nlohmann::json::parse(summary_json);
  std::string row;
  for (const char* m : kFollowingSweepMetrics) {
    if (m != kFollowingSweepMetrics[0]) row += ',';
    const auto it = j.find(m);
    if (it == j.end() || it->is_null()) continue;
    if (it->is_number_unsigned())
      row += std::to_string(it->get<std::uint64_t>());
    else if (it->is_number_integer())
      row += std::to_string(it->get<std::int64_t>());
    else
      row += shortest_number(it->get<double>());
  }
  return following_sweep_metrics_header() + "\n" + row + "\n";
}

SweepSummary run_following_sweep(const SweepPlan& plan, const std::vector<config::FollowingScenario>& scenarios,
                                 const std::filesystem::path& dir, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SweepSummary summary;
  summary.steps_noun = "physics";
  const std::vector<PendingRun> pending = pending_runs(
      plan, [&](std::size_t i) { return config::ScenarioSpec(scenarios[i]); }, dir, options.shard, 0, summary);

  std::atomic<std::uint64_t> steps{0};
  run_sweep_jobs(
      pending.size(), options.threads,
      [&](std::size_t k, int threads, const Borrowing& borrowing) {
        const std::size_t i = pending[k].index;
        const std::filesystem::path run_dir = dir / "runs" / plan.runs[i].id;
        FollowingOptions fo;
        fo.threads = threads;
        fo.borrow = borrowing;  // the sweep's idle threads, once its other runs are done
        fo.checkpoint_out = run_dir;  // a stopped or killed sweep goes on from here
        fo.checkpoint_every_s = scenarios[i].output.checkpoint_every_s;
        const std::optional<FollowingCheckpoint> left =
            checkpoint_left_in(run_dir, kFollowingMode, config::ScenarioSpec(scenarios[i]), [&](const CheckpointFile& f) {
              return decode_following_checkpoint(f.payload, checkpoint_state_path(run_dir).string(), scenarios[i],
                                                 run_dir);
            });
        if (left) fo.resume = &*left;
        const FollowingResult r = run_following(scenarios[i], fo);
        OutputSet files = following_outputs(scenarios[i], r);
        files.add(kFollowingSweepMetricsFile, sweep_following_csv(files.files().at("summary.json")));
        files.add("done", pending[k].marker);  // a folder with `done` holds the whole run
        replace_folder(run_dir, files);  // whole, never mixed with a killed attempt; the checkpoint goes too
        std::uint64_t n = r.training ? r.training->metrics.steps : 0;
        for (const auto& sr : r.subjects) n += sr.haptic.steps + sr.passive.steps;
        steps.fetch_add(n);
      },
      options.progress, start);
  summary.ran = pending.size();
  summary.env_steps = steps.load();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace satsim::runner
