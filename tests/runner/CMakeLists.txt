satsim_add_test(runner_test SOURCES stats/statistics_test.cpp gridworld/experiment_test.cpp gridworld/learner_board_test.cpp gridworld/learner_eta_test.cpp LIBS satsim_runner)
# Car-following mode: Wilcoxon test, a short run end to end, training.
target_sources(runner_test PRIVATE stats/wilcoxon_test.cpp following/experiment_test.cpp
               following/training_test.cpp)
# Pictures of runs: gridworld policy/value maps, car-following episode snapshots.
target_sources(runner_test PRIVATE gridworld/pictures_test.cpp gridworld/replay_test.cpp gridworld/figures_test.cpp following/episode_pictures_test.cpp
  following/figures_test.cpp)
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
satsim_add_test(sweep_test SOURCES sweep/file_test.cpp sweep/plan_test.cpp sweep/gridworld_runs_test.cpp sweep/emit_test.cpp
  LIBS satsim_runner)
# satsim bench paper as sweeps: the shipped files at a scale, results read back, report from shards.
target_sources(sweep_test PRIVATE paper/sweeps_test.cpp sweep/results_test.cpp sweep/figures_test.cpp)
# Output folders: default place, whose run, replaced whole (runner/output/run_folder.h).
target_sources(sweep_test PRIVATE output/run_folder_test.cpp)
# The merge command a sharded sweep prints (runner/sweep/merge_hint.h).
target_sources(sweep_test PRIVATE sweep/merge_hint_test.cpp)
# Sweep runs on the worker pool: each run's share of the threads, lending to the last runs, progress.
target_sources(sweep_test PRIVATE sweep/jobs_test.cpp)
# Which runs of a shard are left to run (runner/sweep/runs.h), for either mode.
target_sources(sweep_test PRIVATE sweep/runs_test.cpp)
# By hand: the gridworld sweep's merge (runner/sweep/gridworld_merge.h), the bench paper report (runner/paper/report.h).
target_sources(sweep_test PRIVATE sweep/gridworld_merge_test.cpp paper/report_test.cpp)
# A gridworld sweep run's results read back from files written by hand (runner/sweep/gridworld_results.h).
target_sources(sweep_test PRIVATE sweep/gridworld_results_test.cpp)
add_test(NAME satsim_bench_paper_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/bench_paper_cli_test.sh $<TARGET_FILE:satsim>
          ${CMAKE_CURRENT_BINARY_DIR}/bench_paper_cli)
target_sources(runner_test PRIVATE gridworld/numerical_guard_test.cpp pool/first_failure_test.cpp)
# The one worker pool (runner/pool/worker_pool.h): every job once, the lowest-numbered job's error on 1, 2 and 4 threads;
# threads lent between nested loops (runner/pool/spare_threads.h).
target_sources(runner_test PRIVATE pool/worker_pool_test.cpp pool/spare_threads_test.cpp)
# Direct tests of small pieces: the Wilson interval, output sets and folders, the mode dispatch's answers.
target_sources(runner_test PRIVATE stats/wilson_interval_test.cpp output/output_set_test.cpp mode_dispatch_test.cpp)
# What a gridworld algorithm converged to (runner/gridworld/converged_to.h): goal or no goal, in summary.json.
target_sources(runner_test PRIVATE gridworld/converged_to_test.cpp)
# The gridworld result files' columns (runner/gridworld/result_columns.h), by hand.
target_sources(runner_test PRIVATE gridworld/result_columns_test.cpp gridworld/test_trial_test.cpp)
# The scenario's pedal environments (runner/following/env.h): the keys reach the model unchanged; the seeds.
target_sources(runner_test PRIVATE following/env_test.cpp following/metrics_test.cpp)
# What summary.json says made a run (runner/output/made_by.h); a segment's step log and metrics (runner/following/recorder.h).
target_sources(runner_test PRIVATE output/made_by_test.cpp following/recorder_test.cpp)
# A gridworld run's files (runner/gridworld/outputs.h): curve.csv and summary.json by hand, the tables' names and seeds.
target_sources(runner_test PRIVATE gridworld/outputs_test.cpp)
# A car-following run's files (runner/following/outputs.h) on a result made by hand: summary.json's pooling and
# margins, policy.csv's rows, policy.txt's picture, which files are written.
target_sources(runner_test PRIVATE following/outputs_test.cpp)
# report.md of either mode (runner/gridworld/report.h, runner/following/report.h), whole pages by hand.
target_sources(runner_test PRIVATE gridworld/report_test.cpp following/report_test.cpp)
# `satsim run` of either mode in process (runner/gridworld/run.h, runner/following/run.h): the folder, the printed
# lines, a resumed or refused checkpoint, what a checkpoint is said to hold.
target_sources(runner_test PRIVATE gridworld/run_test.cpp following/run_test.cpp)
# A run request's fields in either mode's options (runner/output/run_request.h).
target_sources(runner_test PRIVATE output/run_request_test.cpp)
target_link_libraries(runner_test PRIVATE nlohmann_json::nlohmann_json)
# Checkpoints and --resume (runner/checkpoint/file.h): file format, both modes stopped and resumed in process.
satsim_add_test(checkpoint_test SOURCES checkpoint/file_test.cpp gridworld/checkpoint_test.cpp
  following/checkpoint_test.cpp LIBS satsim_runner nlohmann_json::nlohmann_json)
# `satsim run` stopped by SIGTERM and SIGKILL as a child process, then --resume (tests/runner/resume_cli_test.cpp).
satsim_add_test(resume_cli_test SOURCES resume_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(resume_cli_test PRIVATE SATSIM_EXE="$<TARGET_FILE:satsim>")
add_dependencies(resume_cli_test satsim)
# Car-following sweeps: defaults, shards and threads give the same bytes, the report by hand, located errors.
satsim_add_test(sweep_following_test SOURCES sweep/following_runs_test.cpp sweep/following_merge_test.cpp LIBS satsim_runner)
target_link_libraries(sweep_following_test PRIVATE nlohmann_json::nlohmann_json)
# `satsim sweep` on a car-following sweep with a bad axis key: one line, exit 2, nothing written.
add_test(NAME satsim_sweep_following_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/sweep_following_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_following_cli)
# Each runner/ folder includes only the runner libraries it links, and only runner/mode_dispatch.cpp reaches both modes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME runner_layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/runner/layering_test.py ${PROJECT_SOURCE_DIR})
