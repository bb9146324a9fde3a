#include "runner/sweep/gridworld_runs.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>

#include "config/scenario.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/learner_eta.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/result_columns.h"
#include "runner/output/run_folder.h"
#include "runner/sweep/gridworld_results.h"
#include "runner/sweep/jobs.h"

namespace satsim::runner {

std::string sweep_algorithms_csv(const std::vector<AlgorithmResult>& results) {
  std::string out = result_header(kAlgorithmColumns) + '\n';
  for (const auto& r : results) append_result_row(out, learner::algorithm_name(r.algorithm), r, kAlgorithmColumns);
  return out;
}

std::vector<config::GridScenario> load_gridworld_sweep_scenarios(const SweepSpec& spec, const SweepPlan& plan) {
  return load_sweep_runs_as<config::GridScenario>(spec, plan,
                                                  "is not a gridworld scenario (see runner/sweep/following_runs.h)",
                                                  [](const config::GridScenario&, const SweepRun&) {});
}

namespace {

// Learners of a run in all: its progress unit.
std::size_t learners_of(const config::GridScenario& s) {
  return s.algorithms.size() * static_cast<std::size_t>(s.random_world ? s.worlds : 1) *
         static_cast<std::size_t>(s.experiment.learners);
}

}  // namespace

SweepSummary run_sweep(const SweepPlan& plan, const std::vector<config::GridScenario>& scenarios,
                       const std::filesystem::path& dir, const SweepRunOptions& options) {
  return run_sweeps({{&plan, &scenarios, dir}}, options);
}

SweepSummary run_sweeps(const std::vector<SweepPart>& parts, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  struct Pending {
    const SweepPart* part;
    PendingRun run;
  };
  SweepSummary summary;
  std::vector<Pending> pending;
  std::size_t offset = 0;
  for (const auto& part : parts) {
    const auto scenario_of = [&](std::size_t i) { return config::ScenarioSpec((*part.scenarios)[i]); };
    for (PendingRun& run : pending_runs(*part.plan, scenario_of, part.dir, options.shard, offset, summary))
      pending.push_back({&part, std::move(run)});
    offset += part.plan->runs.size();
  }

  std::atomic<std::uint64_t> steps{0};
  // Learners finished by this call, and those resumed runs had finished before it: two
  // counts, so that a reader of both never mistakes one for the other.
  std::atomic<std::size_t> learners_made{0}, learners_resumed{0};
  std::size_t learners_total = 0;
  std::vector<LearnerEta::Run> eta_runs;
  for (const Pending& p : pending) {
    const auto& scenario = (*p.part->scenarios)[p.run.index];
    learners_total += learners_of(scenario);
    eta_runs.push_back({scenario.algorithms, learners_of(scenario) / std::max<std::size_t>(1, scenario.algorithms.size())});
  }
  LearnerEta eta(std::move(eta_runs), options.threads);
  std::function<void(const SweepProgress&)> progress;
  if (options.progress)
    progress = [&](const SweepProgress& runs) {
      SweepProgress p = runs;
      p.learners_resumed = learners_resumed.load();
      p.learners_done = p.learners_resumed + learners_made.load();
      p.learners_total = learners_total;
      p.eta_s = eta.eta_s();
      options.progress(p);
    };
  run_sweep_jobs(
      pending.size(), options.threads,
      [&](std::size_t k, int threads, const Borrowing& borrowing) {
        const Pending& p = pending[k];
        const auto& scenario = (*p.part->scenarios)[p.run.index];
        const std::filesystem::path run_dir = p.part->dir / "runs" / p.part->plan->runs[p.run.index].id;
        ExperimentOptions eo;
        eo.threads = threads;
        eo.borrow = borrowing;  // the sweep's idle threads, once its other runs are done
        eo.checkpoint_out = run_dir;  // a stopped or killed sweep goes on from here
        eo.checkpoint_every_s = scenario.checkpoint_every_s;
        const std::optional<GridCheckpoint> left =
            checkpoint_left_in(run_dir, kGridworldMode, config::ScenarioSpec(scenario), [&](const CheckpointFile& f) {
              return decode_grid_checkpoint(f.payload, checkpoint_state_path(run_dir).string(),
                                            grid_checkpoint_shape(scenario));
            });
        std::size_t counted = 0;  // this run's learners in learners_made or learners_resumed
        std::uint64_t steps_before = 0;  // taken before this call: not in the summary's steps
        if (left) {
          eo.resume = &*left;
          const GridCheckpointCounts n = count_learners(*left);
          counted = n.finished;
          steps_before = n.env_steps;
          learners_resumed.fetch_add(counted);
        }
        if (options.progress) {  // timed only when shown: counting the steps scans every slot
          eta.start(k, LearnerEta::now_s(), threads);
          eo.eta = &eta;  // told every learner's steps before each progress call
          eo.eta_run = k;
        }
        eo.progress = [&](std::size_t done, std::size_t) {
          if (done > counted) {  // a resumed run's first reports are its checkpoint's learners
            learners_made.fetch_add(done - counted);
            counted = done;
          }
        };
        const auto results = run_grid_experiment(scenario, eo);
        learners_made.fetch_add(learners_of(scenario) - counted);
        auto files = gridworld_outputs(scenario, results);
        files.add("sweep_worlds.csv", worlds_csv(results));  // what merge reads: worlds.csv's text
        files.add("sweep_algorithms.csv", sweep_algorithms_csv(results));
        files.add("done", p.run.marker);  // a folder with `done` holds the whole run
        replace_folder(run_dir, files);  // whole, never mixed; the checkpoint goes with the old folder
        std::uint64_t run_steps = 0;
        for (const auto& r : results) run_steps += r.env_steps;
        steps.fetch_add(run_steps - std::min(run_steps, steps_before));
      },
      progress, start);
  summary.ran = pending.size();
  summary.env_steps = steps.load();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace satsim::runner
