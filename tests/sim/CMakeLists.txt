# tests for sim/: one folder per sim/ folder, as the sources are laid out.
add_subdirectory(car)
add_subdirectory(gridworld)
