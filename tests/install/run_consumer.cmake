# The install test (cmake -P): installs the build tree into BUILD/install-test, configures and
# builds tests/install/consumer against it (its own build folder, the same generator), runs the
# consumer and the installed program. Any failed step fails the test. The consumer is built with
# the compiler (COMPILER) and sanitizers (SANITIZE) of the build, whose static libraries need them.
foreach(v BUILD SOURCE GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_consumer.cmake needs -D${v}=...")
  endif()
endforeach()
set(prefix "${BUILD}/install-test")
set(work "${BUILD}/install-consumer")
file(REMOVE_RECURSE "${prefix}" "${work}")

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

step(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
foreach(f bin/vmbeam include/fem/mesh.h include/dynamics/integrators/make_integrator.h
          include/numerics/parameter_error.h lib/cmake/vmbeam/vmbeamConfig.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
# Only the libraries' headers are installed, not the program's or the tests'.
if(EXISTS "${prefix}/include/apps" OR EXISTS "${prefix}/include/tests")
  message(FATAL_ERROR "the program's or the tests' headers were installed")
endif()
set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE}" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
step(${CMAKE_COMMAND} -S "${SOURCE}/tests/install/consumer" -B "${work}" -G "${GENERATOR}"
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${COMPILER}" ${flags})
step(${CMAKE_COMMAND} --build "${work}")
step("${work}/consumer")
step("${prefix}/bin/vmbeam" check "${SOURCE}/meshes/paper.toml")
