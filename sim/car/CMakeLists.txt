# sim/car: the Bullet car-following world, pedal, drivers and sensors (Section 5).
# Bullet stays private: no public header of this library includes a Bullet header.
add_library(satsim_car STATIC
  powertrain.cpp
  road_world.cpp
  lead_profile.cpp
  lead_controller.cpp
)
target_link_libraries(satsim_car PUBLIC satsim_core PRIVATE ${BULLET_LIBRARIES} satsim_warnings)
target_include_directories(satsim_car SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
