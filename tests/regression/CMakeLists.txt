# Regression runs: `satsim check` on the scenarios here (bands and golden hashes in
# each file's [expectations]), negative controls that must fail, and the unit tests
# of the expectations reader and the checker (tests/config/expectations_test.cpp,
# tests/runner/check/check_test.cpp, where their sources are mirrored).
satsim_add_test(check_test SOURCES ${PROJECT_SOURCE_DIR}/tests/config/expectations_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/runner/check/check_test.cpp LIBS satsim_runner)
# `satsim validate` on scenario and sweep files (runner/check/validate_file.h).
target_sources(check_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/runner/check/validate_file_test.cpp)

file(GLOB regression_scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
add_test(NAME regression_check
  COMMAND satsim check ${regression_scenarios} --threads 2 --quiet
          --junit ${CMAKE_CURRENT_BINARY_DIR}/regression-junit.xml)
set_tests_properties(regression_check PROPERTIES TIMEOUT 600 PROCESSORS 2)

# A band that a learner swapped for greedy still passes would catch nothing: these must exit 1.
file(GLOB negative_scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/negative/*.toml)
foreach(f ${negative_scenarios})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME regression_negative_control.${stem}
    COMMAND sh -c "\"$0\" check \"$1\" --threads 2 --quiet >/dev/null; test $? -eq 1" $<TARGET_FILE:satsim> ${f})
  set_tests_properties(regression_negative_control.${stem} PROPERTIES TIMEOUT 300 PROCESSORS 2)
endforeach()
