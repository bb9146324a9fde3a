# `cmake --install build [--prefix P]`: the tool, the static libraries with their public headers
# and a package config (find_package(satsim): imported targets satsim::learner, ...), the shipped
# scenarios and the Python package (python/CMakeLists.txt).
#   P/bin/satsim
#   P/lib/libsatsim_*.a, P/lib/cmake/satsim/satsimConfig.cmake (+ Version, Targets)
#   P/include/satsim/<folder>/*.h  (include as "learner/satisficing_learner.h")
#   P/share/satsim/scenarios/      (found by the tool relative to its executable: app/data_dir.h)
#   P/${SATSIM_PYTHON_INSTALL_DIR}/satsim/
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SATSIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/satsim)
set(SATSIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/satsim)
set(SATSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/satsim)

# The build tree has the install's layout for data: build/share/satsim/scenarios -> scenarios/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/satsim)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/satsim/scenarios)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_BINARY_DIR}/share/satsim/scenarios SYMBOLIC)
endif()

# runner is one library a folder (runner/CMakeLists.txt); satsim::runner is all of them.
set(SATSIM_LIBRARIES core learner gridworld car render config runner runner_stats runner_pool runner_checkpoint
  runner_output runner_gridworld runner_following runner_sweep runner_paper runner_dispatch runner_check)
foreach(lib ${SATSIM_LIBRARIES})
  set_target_properties(satsim_${lib} PROPERTIES EXPORT_NAME ${lib})
  add_library(satsim::${lib} ALIAS satsim_${lib})
endforeach()
# satsim_warnings is a private (build-only) interface; it is exported empty of flags for consumers.
install(TARGETS satsim_warnings EXPORT satsimTargets)
set_target_properties(satsim_warnings PROPERTIES EXPORT_NAME warnings)
list(TRANSFORM SATSIM_LIBRARIES PREPEND satsim_ OUTPUT_VARIABLE SATSIM_LIBRARY_TARGETS)
install(TARGETS ${SATSIM_LIBRARY_TARGETS} EXPORT satsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${SATSIM_INSTALL_INCLUDEDIR})
install(TARGETS satsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir core learner sim/gridworld sim/car render config runner)
  install(DIRECTORY ${dir}/ DESTINATION ${SATSIM_INSTALL_INCLUDEDIR}/${dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/satsim/version.h DESTINATION ${SATSIM_INSTALL_INCLUDEDIR}/satsim)
install(DIRECTORY scenarios/ DESTINATION ${SATSIM_INSTALL_DATADIR}/scenarios)

install(EXPORT satsimTargets NAMESPACE satsim:: DESTINATION ${SATSIM_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/satsimConfig.cmake.in ${CMAKE_BINARY_DIR}/satsimConfig.cmake
  INSTALL_DESTINATION ${SATSIM_INSTALL_CMAKEDIR} PATH_VARS SATSIM_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/satsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/satsimConfig.cmake ${CMAKE_BINARY_DIR}/satsimConfigVersion.cmake
  DESTINATION ${SATSIM_INSTALL_CMAKEDIR})
