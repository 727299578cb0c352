# vmbeam_add_test(NAME LABEL label SOURCES ... LIBS ...): one GoogleTest executable,
# registered test by test with CTest and tagged with a label (unit, verification,
# validation, cli).
include(GoogleTest)
function(vmbeam_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main vmbeam_warnings)
  # Tests are not layered: they reach shared test code by its path from the root
  # ("tests/support/counting_malloc.h"); the libraries' paths hold their own headers only.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${ARG_LABEL}
    DISCOVERY_TIMEOUT 60)
endfunction()
