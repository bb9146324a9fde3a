# libFuzzer targets (configure with clang and -DSATSIM_FUZZ=ON; tools/fuzz.sh does it all).
# Every library is built with -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt);
# the targets add the libFuzzer driver. A crash, a leak, undefined behaviour, a hang or an
# exception other than satsim::InputError is a bug.
foreach(target scenario_fuzz map_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE satsim_config satsim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
