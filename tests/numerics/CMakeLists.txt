vmbeam_add_test(numerics_unit_tests LABEL unit
  SOURCES test_gauss_legendre.cpp test_parameter_error.cpp test_banded_factor.cpp test_general_text.cpp
  LIBS vmbeam_numerics)
