# tests for runner: see tests/CMakeLists.txt (satsim_add_test)
