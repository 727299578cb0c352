# vmbeam_integrators: time integration of M(t) a + C(t) v + K(t) u = f(t) (Newmark, HHT,
# generalized-alpha, central difference) and the effective-matrix solver (on numerics'
# CHOLMOD, LAPACK band and KLU factors, behind linear_solver.h). Knows
# nothing of finite elements.
add_library(vmbeam_integrators
  central_difference.cpp
  effective_solver.cpp
  generalized_alpha.cpp
  integrator.cpp
  linear_solver.cpp
  make_integrator.cpp
  pattern_ops.cpp
)
vmbeam_export_headers(vmbeam_integrators dynamics/integrators INSTALL)
target_link_libraries(vmbeam_integrators
  PUBLIC vmbeam_numerics Eigen3::Eigen CHOLMOD::CHOLMOD
  PRIVATE vmbeam_warnings)
