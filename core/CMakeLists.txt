# core: seeded randomness, the input-error type, atomic file output and CSV.
# Everything else may depend on core; core depends on nothing of ours.
add_library(satsim_core STATIC input_error.cpp atomic_file.cpp stop_request.cpp did_you_mean.cpp csv.cpp file_lookup.cpp)
target_include_directories(satsim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/satsim>)
target_link_libraries(satsim_core PRIVATE satsim_warnings)
