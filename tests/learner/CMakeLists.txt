# tests for learner: see tests/CMakeLists.txt (satsim_add_test)
