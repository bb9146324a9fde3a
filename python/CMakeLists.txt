# python: the `satsim` Python package (pybind11). The compiled module `_satsim` and the
# pure-Python files of python/satsim/ are assembled in ${CMAKE_CURRENT_BINARY_DIR}/satsim,
# so `PYTHONPATH=build/python python3 -c "import satsim"` works from the build tree, and
# `cmake --install` copies the same folder to ${SATSIM_PYTHON_INSTALL_DIR}/satsim.
# One file per wrapped concept: src/module.cpp registers src/<concept>_binding.cpp.
pybind11_add_module(_satsim MODULE
  src/module.cpp
  src/errors_binding.cpp
  src/rng_binding.cpp
  src/gridworld_binding.cpp
  src/learner_binding.cpp
  src/pedal_binding.cpp
  src/run_binding.cpp
  src/image_array.cpp
  src/action_argument.cpp)
target_link_libraries(_satsim PRIVATE satsim_runner satsim_render satsim_warnings)
set(SATSIM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/satsim)
set_target_properties(_satsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SATSIM_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied next to the module at build time (a change rebuilds them).
file(GLOB SATSIM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/satsim/*.py)
set(SATSIM_PYTHON_COPIES "")
foreach(src ${SATSIM_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${SATSIM_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${SATSIM_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND SATSIM_PYTHON_COPIES ${SATSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(satsim_python ALL DEPENDS _satsim ${SATSIM_PYTHON_COPIES})

install(DIRECTORY ${SATSIM_PYTHON_PACKAGE_DIR} DESTINATION ${SATSIM_PYTHON_INSTALL_DIR}
  COMPONENT python PATTERN "__pycache__" EXCLUDE)

if(SATSIM_BUILD_TESTS)
  # pytest on the build tree's package (python/tests), and the examples as tests.
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LP_NUM_THREADS=2;SATSIM_TEST_SATSIM=$<TARGET_FILE:satsim>;SATSIM_TEST_SOURCE_DIR=${PROJECT_SOURCE_DIR};SATSIM_TEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/test_work")
endif()

if(SATSIM_BUILD_TESTS)
  # The examples of examples/python run as tests (README "Python").
  add_test(NAME python_example_train_gridworld
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/train_gridworld.py)
  add_test(NAME python_example_random_agent_frame
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/random_agent_frame.py
            ${CMAKE_CURRENT_BINARY_DIR}/random_agent.png)
  add_test(NAME python_example_train_pedal
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/train_pedal.py)
  add_test(NAME python_example_random_pedal_frame
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/random_pedal_frame.py
            ${CMAKE_CURRENT_BINARY_DIR}/random_pedal.png)
  set_tests_properties(python_example_train_gridworld python_example_random_agent_frame
                       python_example_train_pedal python_example_random_pedal_frame PROPERTIES
    TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LP_NUM_THREADS=2")
  set_tests_properties(python_example_train_gridworld PROPERTIES PASS_REGULAR_EXPRESSION "path length [0-9]+ steps")
  set_tests_properties(python_example_train_pedal PROPERTIES PASS_REGULAR_EXPRESSION "policy force states: [0-9]+ of 81")
endif()
