# hotpress_coupling: the process schedule, the scene (parameter file -> which
# modules run), the interface maps, the coupled time loop; and the CLI.
add_library(hotpress_coupling
  process_schedule.cc
  scene_sections.cc
  scene_dem_sections.cc
  scene_file.cc
  run_output.cc
  specimen_source.cc
  measured_data.cc
  tooling.cc
  mpi_session.cc
  process_run.cc
  cli.cc
  sundials_adapter.cc
  cli_calibrate.cc
  cli_plot.cc
  cli_bench.cc
  cli_study.cc
  checkpoint.cc
)
target_include_directories(hotpress_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_coupling PUBLIC hotpress_dem hotpress_fem hotpress_viz hotpress_parameters VTK::CommonCore)
target_compile_definitions(hotpress_coupling PRIVATE HOTPRESS_VERSION="${PROJECT_VERSION}")
hotpress_use_deal_ii(hotpress_coupling)

add_executable(hotpress main.cc)
target_link_libraries(hotpress PRIVATE hotpress_coupling)
