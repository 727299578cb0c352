# The Python module's tests (unittest), with the built module on PYTHONPATH.
add_test(NAME python_module
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES
  LABELS cli TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VMBEAM_EXE=$<TARGET_FILE:vmbeam>")
