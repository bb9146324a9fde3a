# A consumer of the installed satsim C++ libraries (tests/install/consumer_test.sh builds it
# against `cmake --install build --prefix <tmp>`).
cmake_minimum_required(VERSION 3.25)
project(satsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(satsim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE satsim::learner satsim::gridworld)
target_compile_definitions(consumer PRIVATE SATSIM_DATA_DIR="${satsim_DATA_DIR}")
