# libFuzzer targets (configure with clang and -DSATSIM_FUZZ=ON; tools/fuzz.sh does it all).
# Every library is built with -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt);
# the targets add the libFuzzer driver. A crash, a leak, undefined behaviour, a hang or an
# exception other than satsim::InputError is a bug. One target per parser or decoder of
# user input; tools/fuzz.sh lists them with their dictionaries and seed corpora.
set(SATSIM_FUZZ_TARGETS scenario_fuzz map_fuzz override_fuzz step_log_fuzz trace_fuzz table_fuzz
  sweep_fuzz checkpoint_fuzz merge_csv_fuzz)
foreach(target ${SATSIM_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE satsim_config satsim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# Sweep files, checkpoints and merged CSVs are read by runner/.
foreach(target sweep_fuzz checkpoint_fuzz merge_csv_fuzz)
  target_link_libraries(${target} PRIVATE satsim_runner)
endforeach()
