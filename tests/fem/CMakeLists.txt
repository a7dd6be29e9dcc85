# Tests of the tooling (fem/). They need MPI initialized before anything of
# deal.II's parallel machinery runs, so they link their own main
# (gtest_mpi_main.cc: MPI_InitFinalize around RUN_ALL_TESTS) instead of
# GTest::gtest_main, and are registered here rather than through
# hotpress_add_gtest. Every test name starts with "fem." (ctest -R fem).

add_library(hotpress_fem_gtest_main OBJECT gtest_mpi_main.cc)
target_link_libraries(hotpress_fem_gtest_main PRIVATE GTest::gtest hotpress_deal_ii)

function(hotpress_add_fem_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:hotpress_fem_gtest_main>)
  target_link_libraries(${name} PRIVATE hotpress_fem GTest::gtest)
  target_compile_definitions(${name} PRIVATE HOTPRESS_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()

# Serial unit tests, one CTest test per GoogleTest case.
hotpress_add_fem_test(test_fem
  test_tooling_parameters.cc
  test_tooling_analytic.cc
  test_tooling_interface.cc)
gtest_discover_tests(test_fem TEST_PREFIX "fem." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit")

# The same model on two MPI processes: compared with a serial model on each
# rank (MPI_COMM_SELF) and with the analytic Lame solution.
hotpress_add_fem_test(test_fem_mpi test_tooling_mpi.cc)
add_test(NAME fem.mpi_np2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --allow-run-as-root --oversubscribe
          ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_fem_mpi> ${MPIEXEC_POSTFLAGS})
set_tests_properties(fem.mpi_np2 PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 120)
