# sim/gridworld: maps, random worlds and slip dynamics (Section 4). No Bullet.
add_library(satsim_gridworld INTERFACE)
target_link_libraries(satsim_gridworld INTERFACE satsim_core)
