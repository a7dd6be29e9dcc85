# hotpress_viz: VTK writers (particles, contacts, ParaView series), the run's
# ParaView output, its gnuplot plots and what the standard picture shows.
# Depends on dem/ and VTK's data and XML modules, never on coupling/ or
# deal.II: the tooling .vtu is written by fem/ and only referenced.
add_library(hotpress_viz
  particle_fields.cc
  display_frame.cc
  particle_vtk_writer.cc
  pvd_series.cc
  run_visualization.cc
  gnuplot.cc
  run_plots.cc
  snapshot_scene.cc
)
target_include_directories(hotpress_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_viz
  PUBLIC hotpress_dem hotpress_common
  PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
target_compile_options(hotpress_viz PRIVATE ${HOTPRESS_WARNINGS})

# hotpress_viz_render: the standard picture rendered offscreen (viz/snapshot.h),
# the only library that links VTK's OpenGL rendering.
add_library(hotpress_viz_render
  snapshot.cc
  snapshot_render.cc
)
target_include_directories(hotpress_viz_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_viz_render
  PUBLIC hotpress_viz
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
          VTK::IOImage VTK::IOXML VTK::FiltersSources VTK::FiltersGeneral VTK::FiltersGeometry
          VTK::FiltersCore)
target_compile_options(hotpress_viz_render PRIVATE ${HOTPRESS_WARNINGS})
# registers the OpenGL implementations of the rendering classes (VTK's object factories)
vtk_module_autoinit(TARGETS hotpress_viz_render
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
