#pragma once
// PNG plots of a run (and of a study) through gnuplot's pngcairo terminal.
//
// write_run_plots(DIR) reads DIR/history.csv (gnuplot reads the columns by
// name; only the header is read here, to choose the curves) and, for the
// measured points, DIR/summary.json (read with common/json.h: scalars
// results.heating_start_s and model_vs_measurement.points[].t_heating_min,
// measured_relative_density, model_relative_density, passed to gnuplot as an
// inline data block). For each plot it writes DIR/plots/NAME.gp (relative
// paths: `cd DIR/plots && gnuplot NAME.gp` re-makes it) and DIR/plots/NAME.png:
//
//   density     relative density, the measured points at
//               x = (heating_start_s + 60 t_heating_min)/60 min and the model
//               at those instants; temperature on the second axis; below it on
//               the same time axis the punch stress (and its target)
//   rate        densification rate against relative density
//   shrinkage   phi_x, phi_y, phi_z, phi_V against time
//   stresses    punch, die radial and wall shear stress (and the target) against time
//   travel      punch travel of the DEM specimen [um] and ram travel of the
//               press [mm] (second axis; coupled and tooling runs) against time
//   tooling     bore radial strain, and max von Mises and hoop stress of the
//               tooling (second axis), against time (tooling and coupled runs)
//
// A plot whose columns are all absent (e.g. density in a tooling-only run) is
// skipped with its reason; a curve whose column is absent is left out.
// Nothing here throws: a missing gnuplot, a missing pngcairo terminal or a
// failing script is reported in PlotReport::skipped, so a run never fails for
// its plots.

#include <string>
#include <vector>

namespace hotpress::viz
{
  struct PlotReport
  {
    std::vector<std::string> files;   ///< PNG files written
    std::vector<std::string> skipped; ///< "NAME: reason" for each plot not written
    std::vector<std::string> notes;   ///< what a written plot lacks (e.g. no measured points)
  };

  /// Writes RUN_DIR/plots/*.png (see above).
  PlotReport write_run_plots(const std::string &run_dir);

  /// Plots every error column of @p study_csv (a column whose name contains
  /// "error", absolute values) against its wall_time_s column, log-log, into
  /// @p png (its script next to it, same stem, .gp).
  PlotReport write_study_plot(const std::string &study_csv, const std::string &png);
} // namespace hotpress::viz
