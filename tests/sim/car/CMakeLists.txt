# tests for sim/car (one executable; each engineer appends its sources to the list).
satsim_add_test(sim_test
  SOURCES
    powertrain_test.cpp
    vehicle_params_test.cpp
    road_world_test.cpp
    lead_profile_test.cpp
    lead_controller_test.cpp
    determinism_test.cpp
    pedal_test.cpp
    sensors_test.cpp
    idm_test.cpp
    driver_test.cpp
    driver_synthetic_test.cpp
    driver_scripted_test.cpp
    distraction_test.cpp
    population_test.cpp
    comfort_test.cpp
    step_log_test.cpp
    step_log_check_test.cpp
    car_following_sim_test.cpp
    finite_check_test.cpp
    pedal_env_test.cpp
  LIBS satsim_car)
# The log row's columns (sim/car/step_record.h): each names its field, in order; a default row.
target_sources(sim_test PRIVATE step_record_test.cpp)
