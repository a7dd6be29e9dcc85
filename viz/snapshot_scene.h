#pragma once
// What the standard picture of a run shows, decided without rendering (so
// that it is tested without a display): which instant of RUN_DIR/vtk/run.pvd,
// which files, which fields in which units and colour ranges, and the
// caption from RUN_DIR/history.csv and RUN_DIR/summary.json.
//
// The picture (viz/snapshot.h renders it): left, the die and punches in
// axial section (the (r, z) mesh and its mirror image about the axis)
// coloured by a tooling stress, with the particles at the real compact's
// position (the die frame of viz/display_frame.h); right, the particles
// close up, spheres of their radii coloured by a particle field. Runs
// without tooling show the particles alone, in the DEM frame (press axis z).

#include <string>
#include <vector>

namespace hotpress::viz
{
  /// A field as drawn: the VTK array, how its values become display values
  /// (display = scale * value + offset, or of the vector's magnitude) and the
  /// colour bar's title with the unit.
  struct SnapshotField
  {
    std::string name;   ///< what the user asks for (--field NAME)
    std::string array;  ///< point array in the VTK file
    double      scale  = 1.0;
    double      offset = 0.0;
    bool        magnitude = false; ///< a vector array drawn by its length
    std::string title;             ///< colour bar title, unit in brackets
    bool        diverging = false; ///< signed: a blue-white-red map symmetric about 0
    bool        fixed_range = false;
    double      lo = 0.0, hi = 1.0; ///< the range when fixed_range
  };

  /// The particle fields the picture can show (the first is the default).
  const std::vector<SnapshotField> &particle_snapshot_fields();
  /// The tooling fields (the first is the default).
  const std::vector<SnapshotField> &tooling_snapshot_fields();
  /// The entry @p name of @p table; throws std::invalid_argument listing the names.
  const SnapshotField &snapshot_field(const std::vector<SnapshotField> &table, const std::string &name,
                                      const std::string &what);

  struct SnapshotRequest
  {
    std::string run_dir;
    std::string output;             ///< PNG file ("" : RUN_DIR/snapshot.png, or snapshot_tMIN.png with a time)
    double      time_min = -1.0;    ///< < 0: the last instant; else the one nearest to it [min]
    std::string particle_field;     ///< "" : the default (neck ratio)
    std::string tooling_field;      ///< "" : the default (hoop stress)
    int         width = 1600, height = 900; ///< pixels
  };

  /// Everything the renderer needs, resolved and checked.
  struct SnapshotScene
  {
    std::string   output;
    double        time_s = 0.0;
    std::string   tooling_file;   ///< "" : none (a DEM-only run)
    std::string   particles_file; ///< "" : none (a tooling-only run)
    SnapshotField tooling_field, particle_field;
    bool          die_frame = false; ///< press axis = VTK y (with tooling), else z
    std::vector<std::string> caption; ///< lines: title, then time, temperature, density
    std::string   particles_note;     ///< what the close-up shows (scale factor)
    std::vector<std::string> notes;   ///< what was chosen for the user (field fallback, instant)
    int           width = 1600, height = 900;
  };

  /// Resolves @p request against the run directory: throws std::invalid_argument
  /// (no such directory, no vtk/run.pvd, unknown field, a field the files do not
  /// carry when it was asked for explicitly) or std::runtime_error (unreadable files).
  SnapshotScene prepare_snapshot(const SnapshotRequest &request);

  /// The point arrays of VTK XML file @p file (.vtp or .vtu), read by VTK.
  std::vector<std::string> point_arrays(const std::string &file);
} // namespace hotpress::viz
