# Tests of vmbeam_integrators. Suite names start with "Integrators" (ctest -R Integrators).
vmbeam_add_test(integrators_unit_tests LABEL unit
  SOURCES test_effective_solver.cpp test_symmetry_check.cpp test_central_difference.cpp
          test_make_integrator.cpp test_linear_solver.cpp test_pattern_ops.cpp
  LIBS vmbeam_integrators)

vmbeam_add_test(integrators_verification_tests LABEL verification
  SOURCES test_bessel_convergence.cpp test_energy_dissipation.cpp test_gyroscopic_newton.cpp
  LIBS vmbeam_integrators)

# Counts malloc calls inside time steps by interposing malloc in this executable only.
vmbeam_add_test(integrators_allocation_tests LABEL unit
  SOURCES test_no_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
  LIBS vmbeam_dynamics)
set_target_properties(integrators_allocation_tests PROPERTIES ENABLE_EXPORTS ON)

# Solve-strategy timings for docs/integrators.md; a program, not a test (speed is never
# asserted by tests).
add_executable(integrators_bench_solver bench_effective_solver.cpp)
target_link_libraries(integrators_bench_solver PRIVATE vmbeam_integrators vmbeam_warnings)
