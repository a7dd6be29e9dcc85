# Tests of viz/: fields against analytic values, the VTK files read back
# through VTK's readers, the ParaView series, the plots (skipped when gnuplot
# is absent) and what the standard picture shows.
hotpress_add_gtest(test_viz
  SOURCES test_particle_fields.cc test_vtk_output.cc test_plots.cc test_snapshot_scene.cc
  LIBS hotpress_viz VTK::IOXML VTK::CommonCore VTK::CommonDataModel
  LABELS unit)

# The standard picture of a short coupled run rendered by `hotpress snapshot`
# (offscreen, under xvfb-run without a display) and its PNG read back.
hotpress_add_gtest(test_snapshot
  SOURCES test_snapshot.cc
  LIBS VTK::IOImage VTK::CommonCore VTK::CommonDataModel
  LABELS cli)
add_dependencies(test_snapshot hotpress)
