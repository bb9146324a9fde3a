# app: the satsim command-line tool (CLI11). Thin: parses flags, calls runner/.
# Progress lines on stderr (app/progress_line.h): a library of its own so tests can drive it with a fake clock.
add_library(satsim_progress STATIC progress_line.cpp)
target_include_directories(satsim_progress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(satsim_progress PRIVATE satsim_warnings)
# The subcommands (app/commands.h) and where the tool finds its scenarios (app/data_dir.h):
# one library, linked by the tool and by tests/app, so neither compiles them again.
# satsim sweep / merge: grids of runs, shards, cluster scripts (docs/SWEEPS.md).
add_library(satsim_commands STATIC run_command.cpp bench_paper.cpp render_command.cpp check_command.cpp data_dir.cpp
            sweep_command.cpp)
target_include_directories(satsim_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(satsim_commands PUBLIC satsim_runner satsim_render satsim_progress PRIVATE satsim_warnings)
# The flags (CLI11 is slow to compile, so it stays in main.cpp).
add_executable(satsim main.cpp)
target_link_libraries(satsim PRIVATE satsim_commands CLI11::CLI11 nlohmann_json::nlohmann_json satsim_warnings)
