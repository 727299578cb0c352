cmake_minimum_required(VERSION 3.25)
project(vmbeam VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Finite-element dynamics of variable-mass slender elastic bodies")

if(PROJECT_SOURCE_DIR STREQUAL PROJECT_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are refused: configure with -B build")
endif()

option(VMBEAM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VMBEAM_BUILD_BENCH "Build the benchmark programs" ON)
set(VMBEAM_SANITIZE "" CACHE STRING
    "Sanitizers to build every target with, as for -fsanitize= (e.g. address,undefined); empty: none")
option(VMBEAM_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only; with VMBEAM_SANITIZE)" OFF)
option(VMBEAM_PYTHON "Build the Python module vmbeam (pybind11; off when it is not found)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# Versions relied on (Debian 12): Eigen 3.4, Spectra 1.0 (template parameters changed from
# 0.9), SuiteSparse 5.12 CHOLMOD and KLU, LAPACK 3.11, toml++ 3.3, CLI11 2.1, fmt 9, nlohmann_json 3.11.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra 1.0 REQUIRED CONFIG)
find_package(CHOLMOD REQUIRED)
find_package(KLU REQUIRED)
# LAPACK's band routines (Debian's liblapack-dev, or libopenblas-dev's LAPACK).
find_package(LAPACK REQUIRED)
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)

# Sanitizers apply to every target, the test programs included (a directory-wide flag on
# purpose: an uninstrumented caller would hide errors in instrumented code). UBSan is made
# fatal, so a report fails the test that caused it instead of scrolling past.
if(VMBEAM_SANITIZE)
  add_compile_options(-fsanitize=${VMBEAM_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VMBEAM_SANITIZE})
  if(VMBEAM_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(VMBEAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VMBEAM_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT VMBEAM_SANITIZE)
    message(FATAL_ERROR "VMBEAM_FUZZ needs VMBEAM_SANITIZE (e.g. address,undefined): a fuzzer "
                        "without sanitizers finds crashes only")
  endif()
endif()

# The Python module links the static libraries into a shared object, so they are built as
# position-independent code; not under sanitizers, whose runtime a plain python3 cannot load.
if(VMBEAM_PYTHON AND NOT VMBEAM_SANITIZE)
  # Debian's interpreter, whose headers python3-dev installs, before any other python3 on PATH.
  if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(WARNING "vmbeam: pybind11 not found (Debian pybind11-dev, python3-dev): the Python module is not built")
    set(VMBEAM_PYTHON OFF)
  endif()
else()
  set(VMBEAM_PYTHON OFF)
endif()

# Warnings for the project's own targets only.
add_library(vmbeam_warnings INTERFACE)
target_compile_options(vmbeam_warnings INTERFACE -Wall -Wextra -Wpedantic)

include(VmbeamHeaders)  # each library's include path holds only its own headers
add_subdirectory(numerics)
add_subdirectory(fem)
add_subdirectory(fluid)
add_subdirectory(dynamics)
add_subdirectory(apps)
include(VmbeamInstall)  # cmake --install: program, libraries, headers, find_package(vmbeam)

if(VMBEAM_FUZZ)
  # Coverage feedback for libFuzzer from the code a deck passes through (the deck reader and
  # the flow and number code it calls); the fuzz target itself links libFuzzer's main.
  foreach(t vmbeam_app vmbeam_fluid vmbeam_numerics)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

# The benchmark counts heap allocations by replacing malloc, which ASan (and TSan, MSan)
# replace themselves: not built under those sanitizers.
if(VMBEAM_BUILD_BENCH AND VMBEAM_SANITIZE MATCHES "address|thread|memory")
  message(STATUS "vmbeam: bench/ not built with VMBEAM_SANITIZE=${VMBEAM_SANITIZE} "
                 "(its allocation counter replaces malloc)")
elseif(VMBEAM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(VMBEAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(VmbeamTesting)
  add_subdirectory(tests)
endif()
