# vmbeam_export_headers(TARGET FOLDER [INSTALL]): TARGET's public include path holds its own
# headers only, spelt from the repository root as today ("fem/mesh.h"): in the build tree a
# folder of its own with a link to FOLDER, installed as include/FOLDER. A library that includes
# a header of a library it does not link no longer compiles, so the layering (DESIGN.md Sec. 3)
# is enforced by the build.
include(GNUInstallDirs)

function(vmbeam_export_headers target folder)
  cmake_parse_arguments(ARG "INSTALL" "" "" ${ARGN})
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  set(link "${root}/${folder}")
  get_filename_component(parent "${link}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  if(NOT IS_SYMLINK "${link}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${link}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(ARG_INSTALL)
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/${folder}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/${folder}"
            FILES_MATCHING PATTERN "*.h")
  endif()
endfunction()
