# learner: satisficing Q-learning and its baselines. Depends on core only —
# never on sim/, render/, config/ or runner/.
add_library(satsim_learner INTERFACE)
target_link_libraries(satsim_learner INTERFACE satsim_core)
