# sim/car: the Bullet car-following world, pedal, drivers and sensors (Section 5).
add_library(satsim_car INTERFACE)
target_link_libraries(satsim_car INTERFACE satsim_core)
