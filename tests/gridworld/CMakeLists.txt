# tests for gridworld: see tests/CMakeLists.txt (satsim_add_test)
