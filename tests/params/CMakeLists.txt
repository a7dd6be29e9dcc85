hotpress_add_gtest(test_params
  SOURCES test_parameters.cc
  LIBS hotpress_parameters
  DEAL_II ON
  LABELS unit)
