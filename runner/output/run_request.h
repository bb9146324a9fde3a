#pragma once
// How `satsim run` asks either mode to run a scenario into its output folder
// (runner/mode_dispatch.h run_scenario; each mode's own: runner/gridworld/run.h,
// runner/following/run.h).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "runner/checkpoint/file.h"

namespace satsim::runner {

// Where a run stands: units finished and in all (learners of a gridworld run, subjects
// tested of a car-following one: run_progress_noun), and the seconds left when the mode
// estimates them (a gridworld run: runner/gridworld/learner_eta.h).
struct RunProgress {
  std::size_t done = 0, total = 0;
  std::optional<double> eta_s;
};

struct RunRequest {
  int threads = 1;                // does not change the outputs
  std::filesystem::path out_dir;  // checkpoints go here while the run goes, the outputs at its end
  std::string origin;             // the scenario file the outputs record (runner/output/run_folder.h)
  const CheckpointFile* resume = nullptr;  // the checkpoint to continue from, or none
  std::function<void(const RunProgress&)> progress;  // called from the calling thread
};

// `Options` (a mode's ExperimentOptions or FollowingOptions) with the request's threads,
// progress and checkpoint folder, checkpointing every `checkpoint_every_s` (the scenario's).
template <class Options>
Options run_options(const RunRequest& request, double checkpoint_every_s) {
  Options o;
  o.threads = request.threads;
  if (request.progress)
    o.progress = [progress = request.progress](std::size_t done, std::size_t total) { progress({done, total, {}}); };
  o.checkpoint_out = request.out_dir;
  o.checkpoint_every_s = checkpoint_every_s;
  return o;
}

}  // namespace satsim::runner
