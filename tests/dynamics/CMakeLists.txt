add_subdirectory(integrators)
add_subdirectory(series)

vmbeam_add_test(dynamics_rocket_tests LABEL verification
  SOURCES test_rocket_systems.cpp
  LIBS vmbeam_dynamics)

vmbeam_add_test(dynamics_transient_options_tests LABEL verification
  SOURCES test_transient_options.cpp
  LIBS vmbeam_dynamics)

vmbeam_add_test(dynamics_solver_backend_tests LABEL verification
  SOURCES test_solver_backends.cpp
  LIBS vmbeam_dynamics)
