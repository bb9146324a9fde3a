# learner_bench: hot-step throughput of the learners (owner: learner).
add_executable(learner_bench learner_bench.cpp)
target_link_libraries(learner_bench PRIVATE satsim_learner benchmark::benchmark satsim_warnings)
