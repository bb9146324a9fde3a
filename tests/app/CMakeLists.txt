# The satsim tool's own parts: progress lines on a fake clock (app/progress_line.h).
satsim_add_test(app_test SOURCES progress_line_test.cpp LIBS satsim_progress)
# The command line end to end: defaults and examples in --help, "did you mean", validate on
# sweep files, the shard merge hint, completion, and docs/satsim.1 equal to `satsim man`.
add_test(NAME satsim_help_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/app/help_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/help_cli)
# Progress on stderr only: --progress always and never give the same output bytes, one 100 % line.
add_test(NAME satsim_progress_cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/app/progress_cli_test.sh $<TARGET_FILE:satsim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/progress_cli)
# Where the tool finds its scenarios (app/data_dir.h), what app/commands.h declares beside the
# subcommands, and a sweep's progress line (app/sweep_progress.h), from the tool's own library.
target_sources(app_test PRIVATE data_dir_test.cpp commands_test.cpp sweep_progress_test.cpp)
target_link_libraries(app_test PRIVATE satsim_commands)
