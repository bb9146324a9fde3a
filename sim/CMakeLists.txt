add_subdirectory(gridworld)
add_subdirectory(car)
