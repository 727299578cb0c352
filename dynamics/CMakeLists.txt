# vmbeam_dynamics: rigid-body flight, the time-dependent rocket system, and the wiring of
# the integrators and the paper's series solution to the rocket. Uses fem and fluid;
# neither knows of it. The integrators (integrators/) and the series solution (series/) are
# libraries of their own that know nothing of finite elements.
add_subdirectory(integrators)
add_subdirectory(series)

add_library(vmbeam_dynamics
  rigid_flight.cpp
  planar_flight.cpp
  frozen_modes.cpp
  rocket_loads.cpp
  field_system.cpp
  axial_system.cpp
  lateral_system.cpp
  rocket_transient.cpp
  output_clock.cpp
)
vmbeam_export_headers(vmbeam_dynamics dynamics INSTALL)
target_link_libraries(vmbeam_dynamics
  PUBLIC vmbeam_fem vmbeam_fluid vmbeam_integrators vmbeam_series Eigen3::Eigen
  PRIVATE vmbeam_warnings)
