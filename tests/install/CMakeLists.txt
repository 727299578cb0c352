# The installed package: cmake --install into the build folder, then a separate project
# (consumer/) built against it with find_package(vmbeam) and vmbeam::dynamics.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DGENERATOR=${CMAKE_GENERATOR} -DCOMPILER=${CMAKE_CXX_COMPILER} "-DSANITIZE=${VMBEAM_SANITIZE}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS unit TIMEOUT 900)
