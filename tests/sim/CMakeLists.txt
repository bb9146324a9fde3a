# tests for sim: see tests/CMakeLists.txt (satsim_add_test)
