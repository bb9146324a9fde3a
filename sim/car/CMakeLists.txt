# sim/car: the Bullet car-following world, pedal, drivers and sensors (Section 5).
# Bullet stays private: no public header of this library includes a Bullet header.
add_library(satsim_car STATIC
  powertrain.cpp
  road_world.cpp
  lead_profile.cpp
  lead_controller.cpp
  pedal.cpp
  idm.cpp
  sensors.cpp
  distraction.cpp
  comfort.cpp
  step_log.cpp
  step_log_check.cpp
  driver.cpp
  driver_synthetic.cpp
  driver_scripted.cpp
  population.cpp
  car_following_sim.cpp
  pedal_env.cpp
  finite_check.cpp
)
target_link_libraries(satsim_car PUBLIC satsim_core PRIVATE ${BULLET_LIBRARIES} satsim_warnings)
target_include_directories(satsim_car SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
