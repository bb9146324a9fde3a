#include "runner/gridworld/run.h"

#include <cstdio>

#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/converged_to.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/learner_eta.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/pictures.h"
#include "runner/output/run_folder.h"

namespace satsim::runner {

std::string run_gridworld_scenario(const config::GridScenario& grid, const RunRequest& request) {
  ExperimentOptions eo = run_options<ExperimentOptions>(request, grid.checkpoint_every_s);
  const std::size_t learners = grid_checkpoint_shape(grid).learners;  // worlds x learners, per algorithm
  LearnerEta eta({{grid.algorithms, learners}}, request.threads);
  if (request.progress) {
    eta.start(0, LearnerEta::now_s(), request.threads);
    eo.eta = &eta;
    eo.progress = [&](std::size_t done, std::size_t total) { request.progress({done, total, eta.eta_s()}); };
  }
  GridCheckpoint state;
  if (request.resume != nullptr) {
    state = decode_grid_checkpoint(request.resume->payload, checkpoint_state_path(request.out_dir).string(),
                                   grid_checkpoint_shape(grid));
    eo.resume = &state;
  }
  if ((grid.pictures && grid.tables != config::TableOutput::None) || grid.figures)
    check_picture_renderer();  // fail now, not after the whole training run
  const auto results = run_grid_experiment(grid, eo);
  OutputSet files = gridworld_outputs(grid, results);
  files.add(kOriginFile, request.origin + "\n");
  replace_folder(request.out_dir, files);
  std::string text;
  for (const auto& r : results) {
    char line[512];
    std::snprintf(line, sizeof line, "%-18s steady path %.1f  collisions %.3f  %s  (%.1f s)\n",
                  std::string(learner::algorithm_name(r.algorithm)).c_str(), r.steady_path_length,
                  r.steady_collisions, convergence_text(r).c_str(), r.wall_seconds);
    text += line;
  }
  return text;
}

std::string describe_gridworld_checkpoint(const config::GridScenario& grid, const CheckpointFile& file,
                                          const std::string& path) {
  const GridCheckpointShape shape = grid_checkpoint_shape(grid);
  const auto n = count_learners(decode_grid_checkpoint(file.payload, path, shape));
  return std::to_string(n.finished) + " of " + std::to_string(shape.learners * grid.algorithms.size()) +
         " learners finished, " + std::to_string(n.in_progress) + " saved mid-way; no output written yet";
}

}  // namespace satsim::runner
