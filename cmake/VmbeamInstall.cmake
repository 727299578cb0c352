# cmake --install: the vmbeam program, the libraries, their headers (vmbeam_export_headers) and
# a CMake package, so that another project's find_package(vmbeam) gives vmbeam::numerics,
# vmbeam::fem, vmbeam::fluid, vmbeam::integrators, vmbeam::series and vmbeam::dynamics.
include(CMakePackageConfigHelpers)

set(vmbeam_libraries numerics fem fluid integrators series dynamics)
foreach(lib ${vmbeam_libraries})
  set_target_properties(vmbeam_${lib} PROPERTIES EXPORT_NAME ${lib})
  add_library(vmbeam::${lib} ALIAS vmbeam_${lib})  # the same names inside this build
endforeach()
# The warning flags are PRIVATE to each library; a static library's export still names them.
set_target_properties(vmbeam_warnings PROPERTIES EXPORT_NAME warnings)

list(TRANSFORM vmbeam_libraries PREPEND vmbeam_ OUTPUT_VARIABLE vmbeam_library_targets)
install(TARGETS ${vmbeam_library_targets} vmbeam_warnings EXPORT vmbeamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vmbeam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(vmbeam_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vmbeam)
install(EXPORT vmbeamTargets NAMESPACE vmbeam:: DESTINATION ${vmbeam_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vmbeamConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vmbeamConfig.cmake INSTALL_DESTINATION ${vmbeam_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vmbeamConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vmbeamConfig.cmake ${PROJECT_BINARY_DIR}/vmbeamConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake ${PROJECT_SOURCE_DIR}/cmake/FindKLU.cmake
        DESTINATION ${vmbeam_cmake_dir})
