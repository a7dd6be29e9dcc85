// The run's own output sink: history rows go to history.csv, VTK snapshots
// and checkpoints are written when due (trials use a TrialSink instead,
// run/output_sink.h).
#include "run/process_run_impl.h"

namespace hotpress::run
{
  void ProcessRun::CommittedSink::history_row(std::vector<std::string> row) { run_.history_.write_row(row); }

  std::size_t ProcessRun::CommittedSink::history_rows() const { return run_.history_.rows_written(); }

  void ProcessRun::CommittedSink::vtk(const bool force) { run_.vtk_output(force); }

  bool ProcessRun::CommittedSink::checkpoint() { return run_.checkpoint_point(); }

  /// A snapshot now if one is due (or @p force): the tooling mesh (if any)
  /// and the particles, at the same time, into RUN_DIR/vtk (viz/run_visualization.h).
  void ProcessRun::vtk_output(const bool force)
  {
    const double t = s_.loop.t;
    if (!vis_ || (!force && t < outputs_.next_vtk))
      return;
    if (force && outputs_.last_vtk_time >= t)
      return; // this state was written already
    std::string tooling_file;
    const auto &g = scene_.tooling.geometry;
    double      H = g.compact_height;
    if (tooling_)
      {
        const double H_last = s_.interface.last_loads.compact_height;
        tooling_file        = tooling_->write_vtu(vis_->next_tooling_base(), t);
        H                   = H_last > 0.0 ? H_last : H;
      }
    const bool die_frame = tooling_ != nullptr;
    vis_->snapshot(t, dem_.get(), tooling_file, g.compact_bottom(), die_frame ? g.bore_radius : 0.0, H);
    outputs_.last_vtk_time = t;
    while (outputs_.next_vtk <= t)
      outputs_.next_vtk += scene_.output.vtk_interval;
  }
} // namespace hotpress::run
