cmake_minimum_required(VERSION 3.25)
project(satsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SATSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SATSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SATSIM_BUILD_BENCH "Build the Google Benchmark targets" ON)

# Warnings are errors-in-waiting: keep them on for our code only.
add_library(satsim_warnings INTERFACE)
target_compile_options(satsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
# GCC 12 reports -Wrestrict inside libstdc++'s char_traits for `"literal" + std::string`
# at -O2 (GCC bug 105651, a false positive fixed in GCC 13); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(satsim_warnings INTERFACE -Wno-restrict)
endif()
if(SATSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(SATSIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; see tools/fuzz.sh)" OFF)
if(SATSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Bullet REQUIRED)            # module mode: BULLET_INCLUDE_DIRS / BULLET_LIBRARIES
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

# The Python package (python/): ON by default when pybind11 and Python's headers are found.
# Debian's interpreter by default: tools/install-deps.sh installs numpy and pytest for it,
# and a python3 placed first on PATH (a pyenv build, say) may have neither.
# -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the satsim package is built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
if(Python3_Development_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_Development_FOUND AND pybind11_FOUND)
  option(SATSIM_BUILD_PYTHON "Build the satsim Python package (pybind11)" ON)
else()
  option(SATSIM_BUILD_PYTHON "Build the satsim Python package (pybind11)" OFF)
  message(STATUS "satsim: Python package off (needs pybind11-dev and python3-dev)")
endif()
# Where `cmake --install` puts the package folder `satsim/`, relative to the prefix.
set(SATSIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Install folder of the satsim Python package, relative to CMAKE_INSTALL_PREFIX")
if(SATSIM_BUILD_PYTHON)
  # The static libraries are linked into the extension module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# The commit recorded in summary.json (core/version.h.in); empty outside a git checkout.
set(SATSIM_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE SATSIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
  if(NOT git_result EQUAL 0)
    set(SATSIM_GIT_COMMIT "")
  else()
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_dirty ERROR_QUIET)
    if(NOT git_dirty STREQUAL "")
      string(APPEND SATSIM_GIT_COMMIT "+dirty")
    endif()
  endif()
endif()
configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/satsim/version.h @ONLY)

add_subdirectory(core)
add_subdirectory(learner)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(config)
add_subdirectory(runner)
add_subdirectory(app)

include(cmake/install.cmake)

if(SATSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SATSIM_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SATSIM_BUILD_PYTHON=ON needs pybind11 (pybind11-dev) and Python3 Development (python3-dev)")
  endif()
  add_subdirectory(python)
endif()
if(SATSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SATSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
