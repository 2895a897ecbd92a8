# The layering of docs/architecture.md on every #include of include/ and src/ (check_layers.py),
# and the checker's own test on planted violations.
find_program(SOFTGRASP_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SOFTGRASP_TEST_PYTHON)
  find_program(SOFTGRASP_TEST_PYTHON NAMES python3 REQUIRED)
endif()
add_test(NAME architecture.layers
         COMMAND ${SOFTGRASP_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.layers_checker
         COMMAND ${SOFTGRASP_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
