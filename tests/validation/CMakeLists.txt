# The validation report's drift check: validation/report.py --check reruns the report's fast
# subset with this build's vmbeam and fails when a number leaves its stated tolerance against the
# committed validation/results.json (the tolerance table is in validation/REPORT.md, "Drift check").
# The full regeneration of the report is a separate command (README, Validation).
#
# The script needs numpy (Debian's python3-numpy, which python3-matplotlib brings): take the first
# interpreter that has it, Debian's own first, so that a python3 earlier on PATH without numpy
# (a pyenv shim) does not turn the check into an import error.
set(_vmbeam_python_candidates /usr/bin/python3)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  list(APPEND _vmbeam_python_candidates ${Python3_EXECUTABLE})
endif()
set(VMBEAM_VALIDATION_PYTHON "")
foreach(py IN LISTS _vmbeam_python_candidates)
  if(EXISTS "${py}" AND NOT VMBEAM_VALIDATION_PYTHON)
    execute_process(COMMAND "${py}" -c "import numpy, tomllib" RESULT_VARIABLE _ok OUTPUT_QUIET ERROR_QUIET)
    if(_ok EQUAL 0)
      set(VMBEAM_VALIDATION_PYTHON "${py}")
    endif()
  endif()
endforeach()
if(NOT VMBEAM_VALIDATION_PYTHON)
  # Registered anyway, so that a machine without numpy fails the test instead of skipping it.
  set(VMBEAM_VALIDATION_PYTHON /usr/bin/python3)
  message(WARNING "no python3 with numpy and tomllib found: validation_report_drift will fail")
endif()

add_test(NAME validation_report_drift
         COMMAND ${VMBEAM_VALIDATION_PYTHON} ${PROJECT_SOURCE_DIR}/validation/report.py --check
                 --vmbeam $<TARGET_FILE:vmbeam> --out ${CMAKE_CURRENT_BINARY_DIR}/runs
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(validation_report_drift PROPERTIES LABELS validation TIMEOUT 300)
