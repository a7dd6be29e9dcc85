# Test support shared by the tests of several folders, not part of the
# simulator: the ODE oracle (SUNDIALS ARKode through deal.II 9.4) that
# tests/coupling/test_two_particle_reference.cc integrates its reference with.
add_library(hotpress_test_support STATIC ode_oracle.cc)
target_include_directories(hotpress_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR})
hotpress_use_deal_ii(hotpress_test_support)

hotpress_add_gtest(test_ode_oracle
  SOURCES test_ode_oracle.cc
  LIBS hotpress_test_support
  DEAL_II ON
  LABELS unit)
