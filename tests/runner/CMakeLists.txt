satsim_add_test(runner_test SOURCES statistics_test.cpp gridworld_experiment_test.cpp learner_board_test.cpp LIBS satsim_runner)
# Car-following mode: Wilcoxon test, a short run end to end, training.
target_sources(runner_test PRIVATE wilcoxon_test.cpp following_run_test.cpp
               following_training_test.cpp)
# Pictures of runs: gridworld policy/value maps, car-following episode snapshots.
target_sources(runner_test PRIVATE gridworld_pictures_test.cpp gridworld_figures_test.cpp episode_pictures_test.cpp
  following_figures_test.cpp)
target_link_libraries(runner_test PRIVATE satsim_render)
# `satsim render` end to end on the logs in tests/data (exit codes 0 and 2, nothing written on a bad log).
add_test(NAME satsim_render_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/render_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}/tests/data
          ${CMAKE_CURRENT_BINARY_DIR}/render_cli)
set_tests_properties(satsim_render_cli PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
# Gridworld run pictures end to end: same bytes for any thread count, a clear failure without GL 3.3.
add_test(NAME satsim_gridworld_pictures_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/gridworld_pictures_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/gridworld_pictures_cli)
# Sweeps: sweep files, expansion, shards, resume, merge, emitters (docs/SWEEPS.md).
satsim_add_test(sweep_test SOURCES sweep_file_test.cpp sweep_plan_test.cpp sweep_execution_test.cpp sweep_emit_test.cpp
  LIBS satsim_runner)
# satsim bench paper as sweeps: the shipped files at a scale, results read back, report from shards.
target_sources(sweep_test PRIVATE sweep_paper_test.cpp sweep_results_test.cpp sweep_figures_test.cpp)
# Output folders: default place, whose run, replaced whole (runner/run_folder.h).
target_sources(sweep_test PRIVATE run_folder_test.cpp)
# The merge command a sharded sweep prints (runner/merge_hint.h).
target_sources(sweep_test PRIVATE merge_hint_test.cpp)
# The number format of the sweep and bench reports (runner/report_text.h).
target_sources(sweep_test PRIVATE report_text_test.cpp)
# Sweep runs on the worker pool: each run's share of the threads, progress; the sweep ETA.
target_sources(sweep_test PRIVATE sweep_jobs_test.cpp sweep_eta_test.cpp)
add_test(NAME satsim_bench_paper_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/bench_paper_cli_test.sh $<TARGET_FILE:satsim>
          ${CMAKE_CURRENT_BINARY_DIR}/bench_paper_cli)
target_sources(runner_test PRIVATE numerical_guard_test.cpp first_failure_test.cpp)
# The one worker pool (runner/worker_pool.h): every job once, the lowest-numbered job's error on 1, 2 and 4 threads.
target_sources(runner_test PRIVATE worker_pool_test.cpp)
# What a gridworld algorithm converged to (runner/converged_to.h): goal or no goal, in summary.json.
target_sources(runner_test PRIVATE converged_to_test.cpp)
target_link_libraries(runner_test PRIVATE nlohmann_json::nlohmann_json)
# Checkpoints and --resume (runner/checkpoint_file.h): file format, both modes stopped and resumed in process.
satsim_add_test(checkpoint_test SOURCES checkpoint_file_test.cpp gridworld_checkpoint_test.cpp
  following_checkpoint_test.cpp LIBS satsim_runner nlohmann_json::nlohmann_json)
# `satsim run` stopped by SIGTERM and SIGKILL as a child process, then --resume (tests/runner/resume_cli_test.cpp).
satsim_add_test(resume_cli_test SOURCES resume_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(resume_cli_test PRIVATE SATSIM_EXE="$<TARGET_FILE:satsim>")
add_dependencies(resume_cli_test satsim)
# Car-following sweeps: defaults, shards and threads give the same bytes, the report by hand, located errors.
satsim_add_test(sweep_following_test SOURCES sweep_following_test.cpp LIBS satsim_runner)
target_link_libraries(sweep_following_test PRIVATE nlohmann_json::nlohmann_json)
# `satsim sweep` on a car-following sweep with a bad axis key: one line, exit 2, nothing written.
add_test(NAME satsim_sweep_following_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/sweep_following_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_following_cli)
# Only runner/mode_dispatch.cpp includes both gridworld and car-following headers (issue #14).
add_test(NAME runner_mode_includes COMMAND sh ${PROJECT_SOURCE_DIR}/tests/runner/mode_includes_test.sh ${PROJECT_SOURCE_DIR})
