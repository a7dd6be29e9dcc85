# hotpress_viz: VTK writers (particles, contacts, ParaView series), the run's
# ParaView output and its gnuplot plots. Depends on dem/ and VTK, never on
# coupling/ or deal.II: the tooling .vtu is written by fem/ and only referenced.
add_library(hotpress_viz
  particle_fields.cc
  display_frame.cc
  particle_vtk_writer.cc
  pvd_series.cc
  run_visualization.cc
  gnuplot.cc
  run_plots.cc
)
target_include_directories(hotpress_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_viz
  PUBLIC hotpress_dem
  PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
target_compile_options(hotpress_viz PRIVATE ${HOTPRESS_WARNINGS})
