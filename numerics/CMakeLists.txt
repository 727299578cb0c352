# vmbeam_numerics: what fem, fluid and dynamics all need and none of them owns: the typed
# parameter error, number text, Gauss-Legendre rules, the CHOLMOD, LAPACK band and KLU
# factors on a fixed pattern and the end-force record. Knows nothing of the physics libraries.
add_library(vmbeam_numerics
  parameter_error.cpp
  number_text.cpp
  csv_text.cpp
  gauss_legendre.cpp
  cholmod_factor.cpp
  banded_factor.cpp
  klu_factor.cpp
)
vmbeam_export_headers(vmbeam_numerics numerics INSTALL)
target_link_libraries(vmbeam_numerics
  PUBLIC Eigen3::Eigen CHOLMOD::CHOLMOD KLU::KLU
  PRIVATE fmt::fmt LAPACK::LAPACK vmbeam_warnings)
