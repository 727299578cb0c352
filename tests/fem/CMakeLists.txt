vmbeam_add_test(fem_unit_tests LABEL unit
  SOURCES test_mass_matrices.cpp test_modal_checks.cpp test_mode_shapes.cpp
          test_shift_invert_indefinite.cpp
  LIBS vmbeam_fem)
vmbeam_add_test(fem_verification_tests LABEL verification
  SOURCES test_frequencies.cpp
  LIBS vmbeam_fem)

# The table, tapered and end-burner grains against hand integration and closed forms.
vmbeam_add_test(fem_grain_tests LABEL verification
  SOURCES test_grain_kinds.cpp
  LIBS vmbeam_fem)

# Counts malloc calls inside time steps with non-uniform grains (malloc interposed in this
# executable only, as tests/dynamics/integrators does).
vmbeam_add_test(fem_grain_allocation_tests LABEL unit
  SOURCES test_grain_no_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
  LIBS vmbeam_dynamics)
set_target_properties(fem_grain_allocation_tests PROPERTIES ENABLE_EXPORTS ON)
# The paper body's frequencies up to 1e5 elements against exact values; the prestress comes
# from dynamics::lateral_prestress, as `vmbeam modes` computes it.
vmbeam_add_test(fem_modal_accuracy_tests LABEL verification
  SOURCES test_modal_accuracy.cpp
  LIBS vmbeam_fem vmbeam_dynamics)
# The modal checks through the program's own wiring (initial shape, deck keys).
vmbeam_add_test(fem_modes_in_app_tests LABEL unit
  SOURCES test_modes_in_app.cpp
  LIBS vmbeam_app)
# The blended and centroid bar masses: dispersion orders against the exact frequencies.
vmbeam_add_test(fem_mass_scheme_tests LABEL verification
  SOURCES test_mass_schemes.cpp
  LIBS vmbeam_fem)

# The port grain: its burn (fluid) and its m_prop(x, t) (fem) against closed forms, the bore
# flow's own march, and the mass balance over a whole burn.
vmbeam_add_test(fem_port_grain_tests LABEL verification
  SOURCES test_port_grain.cpp
  LIBS vmbeam_fem vmbeam_fluid)
# The rigid-rotation pseudo-mode under axis-fixed and follower end loads; the flow-term keys.
vmbeam_add_test(fem_follower_modes_tests LABEL verification
  SOURCES test_follower_modes.cpp
  LIBS vmbeam_app nlohmann_json::nlohmann_json)
# The assembled M, K and K_G mirror exactly (the effective solver's symmetry check relies on it
# for speed, not for correctness).
vmbeam_add_test(fem_exact_symmetry_tests LABEL unit
  SOURCES test_exact_symmetry.cpp
  LIBS vmbeam_fem)
# The per-step refill without per-field quadrature: batched grain values, the shared line-mass
# sampler, the lean consistent sums and the column-run K_G against written-out sums.
vmbeam_add_test(fem_line_mass_sampler_tests LABEL unit
  SOURCES test_line_mass_sampler.cpp
  LIBS vmbeam_fem)
# The batched consistent refill of non-uniform grains against an element-by-element assembly
# on three segments, and every grain's point sampler against its mass() across time intervals.
vmbeam_add_test(fem_grain_refill_tests LABEL unit
  SOURCES test_grain_refill.cpp
  LIBS vmbeam_fem)
