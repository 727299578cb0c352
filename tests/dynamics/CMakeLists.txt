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

# The planar flight model: rigid X, Y, theta with the elastic fields (docs/planar.md).
vmbeam_add_test(dynamics_planar_flight_tests LABEL verification
  SOURCES test_planar_flight.cpp
  LIBS vmbeam_dynamics)

vmbeam_add_test(dynamics_planar_allocation_tests LABEL unit
  SOURCES test_planar_no_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
  LIBS vmbeam_dynamics)
set_target_properties(dynamics_planar_allocation_tests PROPERTIES ENABLE_EXPORTS ON)

# The gas's Coriolis term and follower end loads in the lateral field (docs/flow_terms.md).
vmbeam_add_test(dynamics_flow_terms_tests LABEL verification
  SOURCES test_flow_terms.cpp
  LIBS vmbeam_dynamics)
vmbeam_add_test(dynamics_flow_terms_allocation_tests LABEL unit
  SOURCES test_flow_terms_no_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
  LIBS vmbeam_dynamics)
set_target_properties(dynamics_flow_terms_allocation_tests PROPERTIES ENABLE_EXPORTS ON)

# The Galerkin series with moving breakpoints against hand integration, and the FE against it
# on an end-burner, a tapered grain burning out point by point and the port grain (docs/moving_mass.md Sec. 6).
vmbeam_add_test(dynamics_galerkin_moving_front_tests LABEL verification
  SOURCES test_galerkin_moving_front.cpp
  LIBS vmbeam_app)
vmbeam_add_test(dynamics_fe_galerkin_moving_tests LABEL verification
  SOURCES test_fe_galerkin_moving.cpp
  LIBS vmbeam_app)

# The separable refill of M(t), dM/dt and the rigid projection against the quadrature refill.
vmbeam_add_test(dynamics_separable_mass_tests LABEL unit
  SOURCES test_separable_mass.cpp
  LIBS vmbeam_dynamics)

# One line-mass sampler for both fields: a non-separable grain evaluated once per time.
vmbeam_add_test(dynamics_shared_line_mass_tests LABEL unit
  SOURCES test_shared_line_mass.cpp
  LIBS vmbeam_dynamics)
# A mass that is a constant matrix scaled in time: the integrators take a(t) M_1, M formed on use.
vmbeam_add_test(dynamics_scaled_mass_tests LABEL unit
  SOURCES test_scaled_mass.cpp
  LIBS vmbeam_dynamics)

# The output row's energies and rigid coordinates against dense elastic parts.
vmbeam_add_test(dynamics_output_row_tests LABEL unit
  SOURCES test_output_row.cpp
  LIBS vmbeam_dynamics)
