add_subdirectory(integrators)
add_subdirectory(series)

vmbeam_add_test(dynamics_rocket_tests LABEL verification
  SOURCES test_rocket_systems.cpp
  LIBS vmbeam_dynamics)

vmbeam_add_test(dynamics_transient_options_tests LABEL verification
  SOURCES test_transient_options.cpp
  LIBS vmbeam_dynamics)

# The moving centre of mass and the mass balance of a non-uniform burn (docs/moving_mass.md).
vmbeam_add_test(dynamics_moving_mass_tests LABEL verification
  SOURCES test_moving_mass.cpp test_mass_balance.cpp
  LIBS vmbeam_dynamics)

# The FE transient against the Galerkin series on meshes/tapered.toml: orders in mesh and step.
vmbeam_add_test(dynamics_fe_galerkin_tests LABEL verification
  SOURCES test_fe_galerkin.cpp
  LIBS vmbeam_app)

vmbeam_add_test(dynamics_solver_backend_tests LABEL verification
  SOURCES test_solver_backends.cpp
  LIBS vmbeam_dynamics)

# The separable refill of M(t), dM/dt and the rigid projection against the quadrature refill.
vmbeam_add_test(dynamics_separable_mass_tests LABEL unit
  SOURCES test_separable_mass.cpp
  LIBS vmbeam_dynamics)
