# tests for gridworld: see tests/CMakeLists.txt (satsim_add_test)
satsim_add_test(gridworld_test
  SOURCES grid_map_test.cpp reachability_test.cpp random_world_test.cpp corridor_world_test.cpp grid_world_test.cpp
  optimal_policy_test.cpp
  LIBS satsim_gridworld)
