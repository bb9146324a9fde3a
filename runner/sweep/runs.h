#pragma once
// What the sweep executors of both modes share (runner/sweep/gridworld_runs.h,
// runner/sweep/following_runs.h): how they are asked to run, how they report progress and
// what they did, whether a run's folder already holds it (its `done` marker), and the
// checkpoint a stopped or killed attempt at it left there.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "config/scenario.h"
#include "core/input_error.h"
#include "runner/checkpoint/file.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {

struct SweepProgress {
  std::size_t done = 0;      // runs finished in this call
  std::size_t pending = 0;   // runs this call has to run
  double elapsed_s = 0;
  // Gridworld sweeps: learners finished and in all of this call's runs, so that progress
  // moves within a run too (0 and 0 for car-following sweeps).
  std::size_t learners_done = 0, learners_total = 0;
  // Of learners_done: those a resumed run had finished before this call (its checkpoint's),
  // so that a rate counts only what this call did.
  std::size_t learners_resumed = 0;
  // Gridworld sweeps: seconds left, from the learners' steps (runner/gridworld/learner_eta.h);
  // empty until a learner has finished, or for car-following.
  std::optional<double> eta_s = std::nullopt;
};

struct SweepRunOptions {
  int threads = 1;
  Shard shard;
  // Called from the calling thread about every 200 ms and once at the end.
  std::function<void(const SweepProgress&)> progress;
};

struct SweepSummary {
  std::size_t in_shard = 0, ran = 0, skipped = 0;
  // Steps of the runs run now; a resumed gridworld run counts those since its checkpoint, a
  // car-following one all of its own.
  std::uint64_t env_steps = 0;
  const char* steps_noun = "env";  // what env_steps counts: "env" (gridworld) or "physics" (car-following) steps
  double wall_s = 0;
};

// A run still to run: its index in its plan and the `done` marker it will write.
struct PendingRun {
  std::size_t index = 0;
  std::string marker;
};

// The runs of `plan` in `shard` whose folder DIR/runs/<id> does not hold them finished
// (run i counted as offset + i in the shard, for several plans run as one), in plan
// order; scenario_of(i) is run i's scenario. Adds the runs in the shard and those
// already finished to summary.in_shard and summary.skipped. Creates DIR/runs and writes
// DIR/sweep_plan.toml first, so that every shard's folder holds the plan.
std::vector<PendingRun> pending_runs(const SweepPlan& plan,
                                     const std::function<config::ScenarioSpec(std::size_t)>& scenario_of,
                                     const std::filesystem::path& dir, const Shard& shard, std::size_t offset,
                                     SweepSummary& summary);

// Text of a run's `done` marker: the run's id and the hash of its effective scenario.
std::string run_marker(const SweepRun& run, const config::ScenarioSpec& scenario);

// Whether `run_dir` holds a finished run whose `done` file is exactly `marker` (each mode
// writes its marker from the run's id and the hash of its effective scenario).
bool run_finished(const std::filesystem::path& run_dir, const std::string& marker);

// The checkpoint a stopped or killed attempt at a run left in `run_dir` (a run in flight
// checkpoints into its own folder as `satsim run` does), decoded by decode(file) for its
// mode; nullopt when there is none. One of another scenario (the base changed since) or
// one that does not decode is passed over: the run starts afresh and overwrites it, which
// gives the same bytes.
template <class Decode>
auto checkpoint_left_in(const std::filesystem::path& run_dir, const char* mode, const config::ScenarioSpec& spec,
                        Decode&& decode) -> std::optional<decltype(decode(std::declval<const CheckpointFile&>()))> {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(checkpoint_state_path(run_dir), ec)) return std::nullopt;
  remove_stale_temporaries(run_dir);
  try {
    return decode(read_checkpoint_for(run_dir, mode, scenario_hash(spec)));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// Every run's scenario of a sweep whose base is a `Scenario` (an alternative of
// config::ScenarioSpec), loaded by load_sweep_run and each then passed to check(scenario,
// run), in run order. Throws InputError "base: <not_this_kind>" when the base is the other
// mode's, and load_sweep_run's and check's errors (the first run's that fails).
template <class Scenario, class Check>
std::vector<Scenario> load_sweep_runs_as(const SweepSpec& spec, const SweepPlan& plan, const char* not_this_kind,
                                         Check&& check) {
  std::vector<Scenario> out;
  out.reserve(plan.runs.size());
  for (const auto& run : plan.runs) {
    auto loaded = load_sweep_run(spec, run);
    auto* s = std::get_if<Scenario>(&loaded.spec);
    if (s == nullptr) throw InputError({spec.file, 0, 0}, "base", not_this_kind);
    check(*s, run);
    out.push_back(std::move(*s));
  }
  return out;
}

}  // namespace satsim::runner
