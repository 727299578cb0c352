# vmbeam_fem: mesh, sections, grain, element kernels, assembly and frozen-time modal analysis.
add_library(vmbeam_fem
  grain.cpp
  table_grain.cpp
  tapered_grain.cpp
  end_burner_grain.cpp
  port_grain.cpp
  mesh.cpp
  body.cpp
  element_kernels.cpp
  assembler.cpp
  structural_matrices.cpp
  rigid_modes.cpp
  banded_qr.cpp
  square_root_pencil.cpp
  square_root_shift_invert.cpp
  cholmod_shift_invert.cpp
  modal_analysis.cpp
  quasi_static_force.cpp
  gyroscopic_matrix.cpp
  follower_load.cpp
)
vmbeam_export_headers(vmbeam_fem fem INSTALL)
target_link_libraries(vmbeam_fem
  PUBLIC vmbeam_numerics Eigen3::Eigen Spectra::Spectra CHOLMOD::CHOLMOD
  PRIVATE vmbeam_warnings)
