# render: OSMesa off-screen pictures written as PNG. Never includes Bullet.
add_library(satsim_render INTERFACE)
target_link_libraries(satsim_render INTERFACE satsim_core)
