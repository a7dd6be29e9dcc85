# hotpress_coupling: what joins the DEM and the FEM: the process schedule,
# the tooling facade (the one translation unit that compiles the deal.II
# finite-element headers), the interface maps and the SUNDIALS adapter of the
# iterated interface.
add_library(hotpress_coupling
  process_schedule.cc
  tooling.cc
  interface_maps.cc
  mpi_session.cc
  sundials_adapter.cc
)
target_include_directories(hotpress_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_coupling PUBLIC hotpress_fem hotpress_common)
hotpress_use_deal_ii(hotpress_coupling)
