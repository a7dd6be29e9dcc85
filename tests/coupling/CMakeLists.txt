# Tests of coupling/. The SUNDIALS adapter uses deal.II's serial SUNDIALS wrappers (MPI_COMM_SELF, deal.II vectors):
# no MPI initialization is needed, so they use GoogleTest's own main.
hotpress_add_gtest(test_sundials_adapter
  SOURCES test_sundials_adapter.cc
  LIBS hotpress_coupling
  DEAL_II ON
  LABELS unit)

