# learner_bench: hot-step throughput of the learners (owner: learner).
add_executable(learner_bench learner_bench.cpp)
target_link_libraries(learner_bench PRIVATE satsim_learner benchmark::benchmark satsim_warnings)

# render_bench: off-screen frame rate of the car scene at 640x360 and 1280x720 (owner: render).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE satsim_render benchmark::benchmark satsim_warnings)

# sumo_trace: the synthetic driver behind a recorded lead, as CSV for
# bench/sumo_compare/compare.py (SUMO IDM comparison) (owner: driver).
add_executable(sumo_trace sumo_compare/sumo_trace.cpp)
target_link_libraries(sumo_trace PRIVATE satsim_car satsim_warnings)

# sim_bench: simulated seconds per wall second of one car pair (owner: sim/car WORLD).
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE satsim_car benchmark::benchmark satsim_warnings)

# gridworld_bench: env steps per second of each algorithm training in the corridor world (owner: runner).
add_executable(gridworld_bench gridworld_bench.cpp)
target_link_libraries(gridworld_bench PRIVATE satsim_runner benchmark::benchmark satsim_warnings)
target_compile_definitions(gridworld_bench PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# optimal_policy: value-iteration reference of a map's reward-optimal policy (owner: runner).
add_executable(optimal_policy optimal_policy.cpp)
target_link_libraries(optimal_policy PRIVATE satsim_gridworld satsim_warnings)

# checkpoint_bench: size and write time of a gridworld checkpoint at its largest (owner: resume).
add_executable(checkpoint_bench checkpoint_bench.cpp)
target_link_libraries(checkpoint_bench PRIVATE satsim_runner satsim_warnings)

# pedal_bench: decisions per second of the pedal's training, with and without the runner's
# recorder, for bench/python_bench.py's PedalEnv comparison (owner: runner).
add_executable(pedal_bench pedal_bench.cpp)
target_link_libraries(pedal_bench PRIVATE satsim_runner benchmark::benchmark satsim_warnings)
target_compile_definitions(pedal_bench PRIVATE SATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
