satsim_add_test(core_test SOURCES rng_test.cpp input_error_test.cpp numerical_error_test.cpp did_you_mean_test.cpp
  LIBS satsim_core)
# read_file: bounded reads of regular files only; write_file_atomic (core/atomic_file.h).
target_sources(core_test PRIVATE atomic_file_test.cpp)
target_sources(core_test PRIVATE stop_request_test.cpp)  # SIGINT / SIGTERM requests (core/stop_request.h)
target_sources(core_test PRIVATE csv_test.cpp)  # the one CSV reader and field writer (core/csv.h)
target_sources(core_test PRIVATE number_text_test.cpp)  # shortest, significant-digit and report text (core/number_text.h)
target_sources(core_test PRIVATE file_lookup_test.cpp)  # why an input file cannot be used (core/file_lookup.h)
