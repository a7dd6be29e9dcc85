#pragma once
// The standard picture of a run at an instant, rendered offscreen through
// VTK into a PNG (`hotpress snapshot DIR`, and at the end of a run with
// Output/vtk on): what it shows is decided in viz/snapshot_scene.h.
//
// Library hotpress_viz_render (the only part of viz/ that links OpenGL).
// Debian's VTK renders through X: without a display (DISPLAY unset, as in
// the test suite, on a server or in a container) render_run_snapshot runs
// the hotpress executable again as `xvfb-run -a hotpress snapshot ...` (a
// virtual X server for the time of one picture; Debian packages xvfb and
// xauth, installed by scripts/install_dependencies.sh).

#include "viz/snapshot_scene.h"

#include <string>

namespace hotpress::viz
{
  /// Renders @p scene into scene.output in this process. Needs an X display
  /// (throws std::runtime_error naming what is missing, or if VTK cannot
  /// render or write the file).
  void render_snapshot(const SnapshotScene &scene);

  struct SnapshotResult
  {
    std::string              file;   ///< the PNG written
    double                   time_s = 0.0;
    std::vector<std::string> notes;  ///< what was chosen (fallback field, nearest instant)
  };

  /// prepare_snapshot, then render_snapshot here if there is a display, else
  /// the same through `xvfb-run -a EXECUTABLE snapshot ...` (@p executable:
  /// the hotpress executable; "" = this process's own, which must then be
  /// hotpress). Throws std::invalid_argument for a bad request and
  /// std::runtime_error when no picture could be made (with the reason:
  /// no display and no xvfb-run, a failed render).
  SnapshotResult render_run_snapshot(const SnapshotRequest &request, const std::string &executable = "");

  /// For the end of a run with Output/vtk on: the default picture
  /// RUN_DIR/snapshot.png; never throws. Returns "" when it was written, else
  /// why not (for a warning: a run is not failed over its picture).
  std::string snapshot_at_run_end(const std::string &run_dir);
} // namespace hotpress::viz
