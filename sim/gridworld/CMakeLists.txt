# sim/gridworld: maps, random worlds and slip dynamics (Section 4). No Bullet.
add_library(satsim_gridworld STATIC grid_map.cpp map_text.cpp reachability.cpp random_world.cpp corridor_world.cpp grid_world.cpp optimal_policy.cpp)
target_link_libraries(satsim_gridworld PUBLIC satsim_core PRIVATE satsim_warnings Eigen3::Eigen)
