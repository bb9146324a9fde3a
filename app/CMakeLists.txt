# app: the satsim command-line tool (CLI11). Thin: parses flags, calls runner/.
add_executable(satsim main.cpp run_command.cpp bench_paper.cpp render_command.cpp check_command.cpp)
target_link_libraries(satsim PRIVATE satsim_runner satsim_render CLI11::CLI11 nlohmann_json::nlohmann_json satsim_warnings)
target_compile_definitions(satsim PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# satsim sweep / merge: grids of runs, shards, cluster scripts (docs/SWEEPS.md).
target_sources(satsim PRIVATE sweep_command.cpp bench_paper_report.cpp)
