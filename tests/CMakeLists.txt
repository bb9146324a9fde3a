# One test executable per folder under test; each folder's CMakeLists adds its sources
# to it with satsim_add_test(). Tests mirror sources: learner/x.h <-> tests/learner/x_test.cpp.
function(satsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main satsim_warnings)
  target_compile_definitions(${name} PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
endfunction()

add_subdirectory(core)
add_subdirectory(learner)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(config)
add_subdirectory(runner)
add_subdirectory(regression)
add_subdirectory(catalogue)
add_subdirectory(app)

# The Section 5 study tool (tools/section5_study.py): its statistics by hand (doctest) and a
# tiny study end to end (the never-push control must give 0 %, always-large must fail workload).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME section5_study_doctest COMMAND ${Python3_EXECUTABLE} -m doctest ${CMAKE_SOURCE_DIR}/tools/section5_study.py)
  add_test(NAME section5_study_tiny
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/section5_study_test.py
                   $<TARGET_FILE:satsim> ${CMAKE_CURRENT_BINARY_DIR}/section5_study_tiny)
  set_tests_properties(section5_study_tiny PROPERTIES TIMEOUT 300)
  # tools/bench_status.py on a Section 4.4 bench with one run finished, one stopped and four not started.
  add_test(NAME bench_status_tiny
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/bench_status_test.py
                   $<TARGET_FILE:satsim> ${CMAKE_CURRENT_BINARY_DIR}/bench_status_tiny)
  # tools/satisficing_detours.py on a three-cell world whose route and softmax trials are known by hand.
  # It imports the satsim package, so only where the package is built (not in the sanitizer build).
  if(SATSIM_BUILD_PYTHON)
    add_test(NAME satisficing_detours_tiny
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/satisficing_detours_test.py
                     $<TARGET_FILE:satsim> ${CMAKE_CURRENT_BINARY_DIR}/satisficing_detours_tiny)
    # tools/collision_sources.py on the three-cell world "S.G" at rc 0.7: chosen and slipped
    # collisions of hand-made tables and of the reference policies, all known by hand.
    add_test(NAME collision_sources_tiny
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/collision_sources_test.py
                     $<TARGET_FILE:satsim> ${CMAKE_CURRENT_BINARY_DIR}/collision_sources_tiny)
    # tools/reference_policies.py on the same world: both policies' paths and collisions solved by hand.
    add_test(NAME reference_policies_tiny
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/reference_policies_test.py
                     $<TARGET_FILE:satsim> ${CMAKE_CURRENT_BINARY_DIR}/reference_policies_tiny)
  endif()
endif()

# The installed C++ library: cmake --install into a temporary prefix, then a consumer project
# that find_package(satsim)s it (tests/install/consumer).
add_test(NAME install_consumer
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install_consumer)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
