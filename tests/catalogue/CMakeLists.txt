# Bad-input catalogue: malformed scenarios, maps and flags run through the built
# satsim; catalogue.tsv holds each case's arguments and its exact error line.
satsim_add_test(catalogue_test SOURCES catalogue_test.cpp LIBS)
target_compile_definitions(catalogue_test PRIVATE SATSIM_EXE="$<TARGET_FILE:satsim>")
add_dependencies(catalogue_test satsim)
