# vmbeam_series: the closed-form series solution of the paper's Sec. V (uniform free-free body,
# step end loads), and the Galerkin series on the same modes for a non-uniform grain. Plain
# parameters in, numbers out: knows nothing of finite elements.
add_library(vmbeam_series
  series_problem.cpp
  quadrature.cpp
  bessel_phase.cpp
  variable_mass_oscillator.cpp
  axial_modes.cpp
  quasi_static.cpp
  axial_series.cpp
  lateral_modes.cpp
  lateral_series.cpp
  frobenius.cpp
  modal_integration.cpp
  series_solution.cpp
  dormand_prince.cpp
  galerkin_series.cpp
)
vmbeam_export_headers(vmbeam_series dynamics/series INSTALL)
target_link_libraries(vmbeam_series PUBLIC vmbeam_numerics Eigen3::Eigen PRIVATE vmbeam_warnings)
