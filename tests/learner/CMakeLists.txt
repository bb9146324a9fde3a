# tests for learner: one file per header under learner/ (see tests/CMakeLists.txt, satsim_add_test)
satsim_add_test(learner_test
  SOURCES
    algorithm_test.cpp
    any_learner_test.cpp
    boltzmann_test.cpp
    gain_loss_update_test.cpp
    learner_params_test.cpp
    normalized_softmax_learner_test.cpp
    q_learner_test.cpp
    satisficing_learner_test.cpp
    satisficing_sets_test.cpp
    table_io_test.cpp
    tables_test.cpp
    tabular_learner_test.cpp
    types_test.cpp
    finite_guard_test.cpp
    policy_test.cpp
    test_rule_test.cpp
  LIBS satsim_learner)
