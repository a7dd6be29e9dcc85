# hotpress_fem: the tooling. A deal.II axisymmetric thermo-elastic model of the
# graphite die and the two punches, on a parallel::distributed::Triangulation
# with Trilinos linear algebra. Knows nothing of dem/ (ARCHITECTURE.md).
#
# One translation unit per concern, because deal.II compiles slowly:
#   graphite_properties.cc      graphite tables E(T), nu(T), alpha_mean(T)
#   tooling_parameters.cc       the "Tooling" scene subsection
#   tooling_mesh.cc             the three disconnected bodies, ids
#   tooling_linear_solver.cc    Trilinos direct (Amesos KLU) / CG + ML AMG
#   tooling_model_setup.cc      construction, setup_system(): dofs, supports,
#                               sparsity, geometry-only tables and load vectors
#   tooling_model.cc            assembly, solve, interface quantities, probes
#   tooling_model_output.cc     DataOut (.vtu) of the deformed tooling
add_library(hotpress_fem
  graphite_properties.cc
  tooling_parameters.cc
  tooling_mesh.cc
  tooling_linear_solver.cc
  tooling_model_setup.cc
  tooling_model.cc
  tooling_model_output.cc
)
target_include_directories(hotpress_fem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_fem PUBLIC hotpress_parameters hotpress_common)
target_compile_options(hotpress_fem PRIVATE ${HOTPRESS_WARNINGS})
hotpress_use_deal_ii(hotpress_fem)
