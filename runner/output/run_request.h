#pragma once
// How `satsim run` asks either mode to run a scenario into its output folder
// (runner/mode_dispatch.h run_scenario; each mode's own: runner/gridworld/run.h,
// runner/following/run.h).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "runner/checkpoint/file.h"

namespace satsim::runner {

struct RunRequest {
  int threads = 1;                // does not change the outputs
  std::filesystem::path out_dir;  // checkpoints go here while the run goes, the outputs at its end
  std::string origin;             // the scenario file the outputs record (runner/output/run_folder.h)
  const CheckpointFile* resume = nullptr;  // the checkpoint to continue from, or none
  // Called from the calling thread with the units finished and in all (learners of a
  // gridworld run, subjects tested of a car-following one: run_progress_unit).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// `Options` (a mode's ExperimentOptions or FollowingOptions) with the request's threads,
// progress and checkpoint folder, checkpointing every `checkpoint_every_s` (the scenario's).
template <class Options>
Options run_options(const RunRequest& request, double checkpoint_every_s) {
  Options o;
  o.threads = request.threads;
  o.progress = request.progress;
  o.checkpoint_out = request.out_dir;
  o.checkpoint_every_s = checkpoint_every_s;
  return o;
}

// What a run's progress counts, for the line that shows it: the noun ("learners",
// "subjects tested") and, for a run whose units come in groups trained one after another
// (a gridworld run's algorithms), how many groups there are (0: not grouped).
struct RunProgressUnit {
  std::string noun;
  std::size_t groups = 0;
};

}  // namespace satsim::runner
