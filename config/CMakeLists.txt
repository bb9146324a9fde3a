# config: reads scenario files (TOML, toml++) into the model structs of learner/ and
# sim/, strictly: unknown keys, wrong types and out-of-range values are errors.
add_library(satsim_config STATIC toml_reader.cpp gridworld_scenario.cpp scenario.cpp following_scenario.cpp expectations.cpp resource_estimate.cpp key_table.cpp
            gridworld_keys.cpp following_keys.cpp)
target_link_libraries(satsim_config PUBLIC satsim_core satsim_learner satsim_gridworld satsim_car tomlplusplus::tomlplusplus
  PRIVATE satsim_warnings)
