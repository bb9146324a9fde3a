# runner: where learner/ meets sim/ — experiments, their statistics and their output files.
add_library(satsim_runner STATIC statistics.cpp output_set.cpp gridworld_experiment.cpp gridworld_outputs.cpp
  wilcoxon.cpp following_metrics.cpp following_env.cpp following_recorder.cpp following_training.cpp following_experiment.cpp
  following_outputs.cpp)
# Checkpoints of interrupted runs and --resume (runner/checkpoint_file.h).
target_sources(satsim_runner PRIVATE checkpoint_file.cpp gridworld_checkpoint.cpp learner_board.cpp
  following_checkpoint.cpp)
target_link_libraries(satsim_runner PUBLIC satsim_config satsim_learner satsim_gridworld satsim_car Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json satsim_warnings)
# Pictures of runs (render/ on OSMesa): gridworld policy and value maps, car-following episodes.
target_sources(satsim_runner PRIVATE gridworld_replay.cpp gridworld_pictures.cpp gridworld_figures.cpp
  gridworld_report.cpp episode_pictures.cpp following_figures.cpp following_report.cpp)
target_link_libraries(satsim_runner PUBLIC satsim_render)
# The one worker pool of every parallel loop (runner/worker_pool.h).
target_sources(satsim_runner PRIVATE worker_pool.cpp)
# Car-following sweeps: their runs, metrics and report, on the worker pool.
target_sources(satsim_runner PRIVATE sweep_following.cpp)
# satsim check: expectations of scenario files against their runs.
target_sources(satsim_runner PRIVATE check.cpp)
# Sweeps: sweep files, expansion and plan, resumable execution, merge and report, cluster scripts.
target_sources(satsim_runner PRIVATE sweep_file.cpp sweep_plan.cpp sweep_jobs.cpp sweep_execution.cpp sweep_eta.cpp sweep_merge.cpp sweep_emit.cpp
  sweep_results.cpp sweep_paper.cpp sweep_figures.cpp)
# The output folder of a run: default place, whose run it holds, replaced whole (runner/run_folder.h).
target_sources(satsim_runner PRIVATE run_folder.cpp)
# The merge command a sharded sweep prints (runner/merge_hint.h).
target_sources(satsim_runner PRIVATE merge_hint.cpp)
# What `satsim validate` checks, shared with the Python package (runner/validate_file.h).
target_sources(satsim_runner PRIVATE validate_file.cpp)
# The one place in runner/ that chooses between the modes (runner/mode_dispatch.h).
target_sources(satsim_runner PRIVATE mode_dispatch.cpp)
