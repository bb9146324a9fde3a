# learner: satisficing Q-learning and its baselines. Depends on core only —
# never on sim/, render/, config/ or runner/.
add_library(satsim_learner STATIC
  algorithm.cpp
  any_learner.cpp
  boltzmann.cpp
  learner_params.cpp
  policy.cpp
  normalized_softmax_learner.cpp
  q_learner.cpp
  satisficing_learner.cpp
  table_io.cpp
  tables.cpp)
target_link_libraries(satsim_learner PUBLIC satsim_core PRIVATE satsim_warnings)
