# runner: where learner/ meets sim/ — experiments, their statistics and their output files.
# One library a folder, each linking only what it includes (docs/ARCHITECTURE.md, "runner/"):
#
#   stats, pool, checkpoint, output    neither mode: statistics, the worker pool, checkpoint
#                                      files, output folders
#   gridworld, following               one mode each, on the four above
#   sweep                              sweeps of either mode; its gridworld_* and following_*
#                                      files each include one mode only
#   paper                              `satsim bench paper`: Section 4 as sweeps, and its report
#   mode_dispatch.cpp                  the one place that chooses between the modes
#   check                              `satsim check` and `satsim validate`, mode-neutral
#
# satsim_runner is all of them, for app/, python/ and the tests.
function(satsim_runner_library name)
  add_library(satsim_runner_${name} STATIC ${ARGN})
  target_link_libraries(satsim_runner_${name} PUBLIC satsim_core PRIVATE nlohmann_json::nlohmann_json satsim_warnings)
endfunction()

# Summaries, intervals, the Wilcoxon test and the reports' number format.
satsim_runner_library(stats stats/statistics.cpp stats/wilcoxon.cpp)
# The one worker pool of every parallel loop (runner/pool/worker_pool.h).
satsim_runner_library(pool pool/worker_pool.cpp pool/spare_threads.cpp)
target_link_libraries(satsim_runner_pool PUBLIC Threads::Threads)
# Checkpoint files of interrupted runs (runner/checkpoint/file.h); each mode encodes its own state.
satsim_runner_library(checkpoint checkpoint/file.cpp)
target_link_libraries(satsim_runner_checkpoint PUBLIC satsim_config)
# A run's output files and its folder: default place, whose run it holds, replaced whole.
satsim_runner_library(output output/output_set.cpp output/run_folder.cpp)
target_link_libraries(satsim_runner_output PUBLIC satsim_runner_checkpoint)

# Gridworld experiments (Section 4): learners on the pool, test trials, checkpoints, outputs, pictures.
satsim_runner_library(gridworld gridworld/experiment.cpp gridworld/checkpoint.cpp gridworld/learner_board.cpp gridworld/learner_eta.cpp
  gridworld/replay.cpp gridworld/outputs.cpp gridworld/run.cpp gridworld/pictures.cpp gridworld/figures.cpp gridworld/report.cpp)
target_link_libraries(satsim_runner_gridworld PUBLIC satsim_runner_stats satsim_runner_pool satsim_runner_checkpoint
  satsim_runner_output satsim_config satsim_learner satsim_gridworld satsim_render)
# Car-following experiments (Section 5): training, the test phase, checkpoints, outputs, pictures.
satsim_runner_library(following following/env.cpp following/metrics.cpp following/recorder.cpp following/training.cpp
  following/experiment.cpp following/checkpoint.cpp following/outputs.cpp following/figures.cpp following/report.cpp
  following/episode_pictures.cpp following/run.cpp)
target_link_libraries(satsim_runner_following PUBLIC satsim_runner_stats satsim_runner_pool satsim_runner_checkpoint
  satsim_runner_output satsim_config satsim_learner satsim_car satsim_render)

# Sweeps: sweep files, expansion and plan, resumable execution of either mode, merge and
# report, cluster scripts (docs/SWEEPS.md).
satsim_runner_library(sweep sweep/file.cpp sweep/plan.cpp sweep/runs.cpp sweep/gridworld_results.cpp sweep/jobs.cpp sweep/emit.cpp
  sweep/figures.cpp sweep/results.cpp sweep/merge_hint.cpp sweep/gridworld_runs.cpp sweep/gridworld_merge.cpp
  sweep/following_runs.cpp sweep/following_merge.cpp)
target_link_libraries(satsim_runner_sweep PUBLIC satsim_runner_gridworld satsim_runner_following satsim_runner_stats
  satsim_runner_pool satsim_runner_checkpoint satsim_runner_output)
# satsim bench paper: Section 4 as sweeps at a scale, and the report beside the paper's tables.
satsim_runner_library(paper paper/sweeps.cpp paper/report.cpp)
target_link_libraries(satsim_runner_paper PUBLIC satsim_runner_sweep satsim_runner_gridworld satsim_runner_stats
  satsim_runner_output)

# The one place in runner/ that chooses between the modes (runner/mode_dispatch.h).
satsim_runner_library(dispatch mode_dispatch.cpp)
target_link_libraries(satsim_runner_dispatch PUBLIC satsim_runner_sweep satsim_runner_gridworld satsim_runner_following)
# satsim check (expectations against runs) and what `satsim validate` checks, shared with python/.
satsim_runner_library(check check/check.cpp check/validate_file.cpp)
target_link_libraries(satsim_runner_check PUBLIC satsim_runner_dispatch satsim_runner_sweep satsim_runner_output)

add_library(satsim_runner INTERFACE)
target_link_libraries(satsim_runner INTERFACE satsim_runner_stats satsim_runner_pool satsim_runner_checkpoint
  satsim_runner_output satsim_runner_gridworld satsim_runner_following satsim_runner_sweep satsim_runner_paper
  satsim_runner_dispatch satsim_runner_check)
