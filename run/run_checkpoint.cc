#include "run/run_checkpoint.h"

#include "run/checkpoint.h"
#include "run/process_run_impl.h"

#include <filesystem>

namespace hotpress::run
{
  namespace
  {
    /// The payload after the scene text, in both directions (run/checkpoint.h): one list.
    template <class A>
    void state_io(A &a, const scene::Scene &scene, Snapshot &sn, OutputState &x, viz::RunVisualization *vis)
    {
      io(a, sn.run);
      io(a, sn.dem);
      io(a, sn.schedule);
      io(a, sn.servo_filter);
      bool has_measured = sn.measured.has_value();
      io(a, has_measured);
      if (has_measured != !scene.measured.file.empty())
        throw CheckpointError("the checkpoint and the scene disagree on measured data");
      if (has_measured)
        {
          if (!sn.measured)
            sn.measured.emplace(scene.measured.file);
          io(a, *sn.measured);
        }
      io(a, x);
      bool has_vis = vis != nullptr;
      io(a, has_vis);
      if (has_vis != scene.output.vtk)
        throw CheckpointError("the checkpoint and the scene disagree on Output/vtk");
      if (vis)
        io(a, *vis);
    }
  } // namespace

  std::string history_file(const std::string &dir) { return dir + "/history.csv"; }

  std::unique_ptr<viz::RunVisualization> make_visualization(const scene::Scene &scene, const std::string &dir)
  {
    if (!scene.output.vtk)
      return nullptr;
    const auto &o = scene.output;
    return std::make_unique<viz::RunVisualization>(
      dir, o.vtk_contacts,
      viz::ParticleOutput{o.vtk_velocity, o.vtk_force, o.vtk_stress, o.vtk_particle_contacts, o.vtk_neck_ratio});
  }

  std::string checkpoint_payload(const scene::Scene &scene, Snapshot &snapshot, OutputState &outputs,
                                 viz::RunVisualization *vis)
  {
    CheckpointWriter w;
    std::string      text = scene.prm_as_run;
    io(w, text);
    state_io(w, scene, snapshot, outputs, vis);
    return w.data();
  }

  ParsedCheckpoint read_run_checkpoint(const scene::Scene &scene, const std::string &dir)
  {
    const std::string payload = read_checkpoint_file(dir);
    CheckpointReader  r(payload);
    std::string       text;
    io(r, text);
    if (text != scene.prm_as_run)
      throw CheckpointError("the checkpoint in '" + dir +
                            "' was written by another scene (or other --set overrides): resume "
                            "with the scene and overrides of the run, or with DIR/scene.prm");
    ParsedCheckpoint p;
    p.vis = make_visualization(scene, dir);
    state_io(r, scene, p.snapshot, p.outputs, p.vis.get());
    if (!r.at_end())
      throw CheckpointError("the checkpoint holds more than this hotpress reads (written by another build)");
    const std::string history = history_file(dir);
    if (!std::filesystem::exists(history) || std::filesystem::file_size(history) < p.outputs.history_bytes)
      throw CheckpointError("'" + history + "' is shorter than at the checkpoint: rows were lost");
    return p;
  }
} // namespace hotpress::run

// ------------------------------------------------------------------------
// The run's side: when checkpoints are written, and the resume after set-up.

namespace hotpress::run
{
  /// Writes DIR/checkpoint.bin with the state now (a consistent point: between
  /// steps, outside trials).
  void ProcessRun::write_checkpoint()
  {
    history_.flush();
    OutputState x            = outputs_;
    x.history_bytes          = std::filesystem::file_size(history_file(options_.output_dir));
    x.history_rows           = history_.rows_written();
    Snapshot          sn      = snapshot();
    const std::string payload = checkpoint_payload(scene_, sn, x, vis_.get());
    write_checkpoint_file(options_.output_dir, payload);
  }

  /// A checkpoint if one is due or a stop was asked for; true if the run must stop now.
  bool ProcessRun::checkpoint_point()
  {
    LoopState   &L     = s_.loop;
    const double every = scene_.output.checkpoint_interval;
    const bool   due   = every > 0.0 && L.t >= L.next_checkpoint;
    if (!due && !stop_requested())
      return false;
    if (every > 0.0)
      while (L.next_checkpoint <= L.t)
        L.next_checkpoint += every;
    write_checkpoint();
    if (stop_requested())
      {
        L.interrupted = true;
        return true;
      }
    return false;
  }

  /// After set-up: the parsed state replaces the initial one; history.csv loses
  /// the rows written after the checkpoint and continues from there.
  void ProcessRun::apply_checkpoint()
  {
    ParsedCheckpoint &p = *parsed_;
    if (p.snapshot.dem.particles.size() != dem_->particles().size())
      throw CheckpointError("the checkpoint holds " + std::to_string(p.snapshot.dem.particles.size()) +
                            " particles, the scene's specimen " + std::to_string(dem_->particles().size()));
    restore(p.snapshot);
    outputs_.next_vtk      = p.outputs.next_vtk;
    outputs_.last_vtk_time = p.outputs.last_vtk_time;
    if (p.vis)
      vis_ = std::move(p.vis);
    const std::string file = history_file(options_.output_dir);
    std::filesystem::resize_file(file, p.outputs.history_bytes);
    history_.open(file, table_->names(), /*append=*/true);
    history_.set_rows_written(p.outputs.history_rows);
    // the tooling model is linear and holds no history: solving the last
    // loads again restores its fields (for the VTK output)
    if (tooling_ && s_.interface.exchanges > 0)
      tooling_->solve(s_.interface.last_loads);
  }
} // namespace hotpress::run
