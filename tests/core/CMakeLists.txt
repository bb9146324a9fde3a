satsim_add_test(core_test SOURCES rng_test.cpp input_error_test.cpp LIBS satsim_core)
