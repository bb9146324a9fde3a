# tests for config: see tests/CMakeLists.txt (satsim_add_test)
