# Tests of viz/: fields against analytic values, the VTK files read back
# through VTK's readers, the ParaView series and the plots
# (skipped when gnuplot is absent).
hotpress_add_gtest(test_viz
  SOURCES test_particle_fields.cc test_vtk_output.cc test_plots.cc
  LIBS hotpress_viz VTK::IOXML VTK::CommonCore VTK::CommonDataModel
  LABELS unit)
