# tests for render: see tests/CMakeLists.txt (satsim_add_test)
