# The ParaView output (output.vtk, output.frame, modes -o) against closed forms: a Python script
# (standard library only; VTK's own reader as well when Debian's python3-vtk9 is installed).
set(_vmbeam_output_python /usr/bin/python3)
if(NOT EXISTS ${_vmbeam_output_python})
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(_vmbeam_output_python ${Python3_EXECUTABLE})
endif()
add_test(NAME output_vtk_files
         COMMAND ${_vmbeam_output_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output.py --vmbeam $<TARGET_FILE:vmbeam>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(output_vtk_files PROPERTIES LABELS cli TIMEOUT 300)

# history.csv's number text against printf "%.12g".
vmbeam_add_test(output_history_text_tests LABEL unit
  SOURCES test_history_text.cpp
  LIBS vmbeam_app)
