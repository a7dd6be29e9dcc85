#pragma once
// The ParaView output of a run: snapshots of the particles, the contact
// network and the tooling, indexed as time series in RUN_DIR/vtk/:
//
//   run.pvd   die and particles together at matching times, in the die
//             frame (metres, press axis = VTK y, see display_frame.h):
//               tooling    the .vtu the tooling model wrote (referenced as is)
//               particles  particles_die_NNNN.vtp: the specimen scaled by S
//                          into the bore at the real compact's position
//               contacts   contacts_die_NNNN.vtp (if contacts are on)
//             Without a die frame (bore radius or compact height 0: DEM-only
//             runs) the particle blocks are those of dem.pvd.
//   dem.pvd   the particles and contacts in the DEM frame, true coordinates
//             (press axis z): particles_NNNN.vtp, contacts_NNNN.vtp.
//
// Both indices are rewritten after every snapshot, after its data files
// (see pvd_series.h): a run that stops at any point leaves usable series.
// Nothing is computed or written unless an object is constructed and
// snapshot() called; construction only creates the directory.

#include "dem/engine/dem_system.h"
#include "viz/particle_vtk_writer.h"
#include "viz/pvd_series.h"

#include <string>
#include <tuple>
#include <vector>

namespace hotpress::viz
{
  class RunVisualization
  {
  public:
    /// Output into @p run_dir/vtk (created). @p contacts: also write the
    /// contact network. Throws std::runtime_error if the directory cannot be made.
    RunVisualization(const std::string &run_dir, bool contacts, const ParticleOutput &fields = {});

    /// One snapshot at @p time_s [s] (non-decreasing; a time equal to the
    /// last one replaces that snapshot in the series and deletes its particle
    /// and contact files).
    ///  @p dem            the particles (null: none, e.g. a tooling-only run)
    ///  @p tooling_vtu    the tooling file already written for this time (empty: none)
    ///  @p compact_bottom_m, @p bore_radius_m, @p compact_height_m  where the real
    ///                    compact is in the tooling mesh [m]: z_b (lower punch
    ///                    face), R_bore, H_real(t). Pass bore radius 0 for no die frame.
    /// Throws std::invalid_argument for a decreasing time or a missing
    /// tooling file, std::runtime_error if a file cannot be written.
    void snapshot(double time_s, const dem::DemSystem *dem, const std::string &tooling_vtu,
                  double compact_bottom_m, double bore_radius_m, double compact_height_m);

    /// RUN_DIR/vtk.
    const std::string &directory() const { return dir_; }
    /// Base name (without extension) suggested for the tooling file of the
    /// next snapshot: RUN_DIR/vtk/tooling_NNNN, NNNN as for the particle files.
    std::string next_tooling_base() const;
    /// Every file written and still part of the output (data files, then the
    /// indices run.pvd and dem.pvd once written).
    const std::vector<std::string> &files() const { return files_; }
    const PvdSeries                &run_series() const { return run_; }
    const PvdSeries                &dem_series() const { return dem_series_; }
    unsigned                        snapshots() const { return count_; }

    /// The series state, for checkpoints (run/checkpoint.h).
    auto tie() { return std::tie(run_, dem_series_, files_, count_); }

  private:
    std::string index_text(unsigned k) const;
    void        remember(const std::string &file);
    void        forget_step(const PvdSeries::Step &step);

    std::string              dir_;
    bool                     contacts_;
    ParticleOutput           fields_;
    PvdSeries                run_, dem_series_;
    std::vector<std::string> files_;
    unsigned                 count_ = 0; ///< snapshot() calls that wrote files
  };
} // namespace hotpress::viz
