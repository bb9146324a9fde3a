# app: the satsim command-line tool (CLI11). Thin: parses flags, calls runner/.
add_executable(satsim main.cpp run_command.cpp bench_paper.cpp render_command.cpp check_command.cpp data_dir.cpp)
target_link_libraries(satsim PRIVATE satsim_runner satsim_render CLI11::CLI11 nlohmann_json::nlohmann_json satsim_warnings)
# satsim sweep / merge: grids of runs, shards, cluster scripts (docs/SWEEPS.md).
target_sources(satsim PRIVATE sweep_command.cpp)
# Progress lines on stderr (app/progress_line.h): a library of its own so tests can drive it with a fake clock.
add_library(satsim_progress STATIC progress_line.cpp)
target_include_directories(satsim_progress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(satsim_progress PRIVATE satsim_warnings)
target_link_libraries(satsim PRIVATE satsim_progress)
