satsim_add_test(config_test SOURCES toml_reader_test.cpp gridworld_scenario_test.cpp following_scenario_test.cpp resource_estimate_test.cpp
  fields_test.cpp scenario_test.cpp key_table_test.cpp LIBS satsim_config)
