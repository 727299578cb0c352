# Tests of the closed-form series solution (paper Sec. V). Suites are named Series* so that
# `ctest -R Series` selects them.
vmbeam_add_test(test_series_unit LABEL unit
  SOURCES test_series_modes.cpp
  LIBS vmbeam_series)
vmbeam_add_test(test_series_verification LABEL verification
  SOURCES test_series_axial.cpp test_series_lateral.cpp test_series_deck.cpp
  LIBS vmbeam_series)
# The Galerkin series of a non-uniform body (docs/series.md Sec. 11).
vmbeam_add_test(test_series_galerkin LABEL verification
  SOURCES test_galerkin_series.cpp
  LIBS vmbeam_series)
