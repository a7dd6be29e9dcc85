#pragma once
// What a checkpoint of a process run holds (the payload of DIR/checkpoint.bin,
// whose file format is in run/checkpoint.h), and the resume.
//
// Payload, in this order (one io list, checkpoint_payload_io, for both
// directions):
//   the scene as run (text; a resume with another scene is refused)
//   Snapshot: RunState (loop, interface, statistics), the DEM state, the
//             schedule state, the servo filter, the measured comparison (if
//             the scene names measured data)
//   OutputState: the VTK schedule, history.csv's length in bytes and rows
//   the ParaView series written so far (if Output/vtk)
// Changing the layout means bumping checkpoint_format_version.

#include "coupling/process_schedule.h"
#include "dem/engine/dem_system.h"
#include "run/measured_data.h"
#include "run/run_state.h"
#include "scene/scene.h"
#include "viz/run_visualization.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

namespace hotpress::run
{
  /// What a trial restores and a checkpoint holds of the run's evolving state.
  struct Snapshot
  {
    RunState                          run;
    dem::DemSystem::State             dem;
    coupling::ProcessSchedule::State  schedule;
    double                            servo_filter = 0.0;
    std::optional<MeasuredComparison> measured;
  };

  /// The state of the outputs at a checkpoint.
  struct OutputState
  {
    double        next_vtk = 0.0, last_vtk_time = -INFINITY; ///< [s]
    std::uint64_t history_bytes = 0, history_rows = 0;
    auto          tie() { return std::tie(next_vtk, last_vtk_time, history_bytes, history_rows); }
  };

  /// The VTK writer a scene asks for (null unless Output/vtk).
  std::unique_ptr<viz::RunVisualization> make_visualization(const scene::Scene &scene, const std::string &dir);

  /// The payload of a checkpoint of a run of @p scene.
  std::string checkpoint_payload(const scene::Scene &scene, Snapshot &snapshot, OutputState &outputs,
                                 viz::RunVisualization *vis);

  /// A checkpoint read back and verified whole.
  struct ParsedCheckpoint
  {
    Snapshot                               snapshot;
    OutputState                            outputs;
    std::unique_ptr<viz::RunVisualization> vis; ///< null unless Output/vtk
  };

  /// Reads and checks the checkpoint of @p dir against @p scene (before
  /// anything is written). Throws CheckpointError naming what is wrong.
  ParsedCheckpoint read_run_checkpoint(const scene::Scene &scene, const std::string &dir);

  /// history.csv of @p dir.
  std::string history_file(const std::string &dir);
} // namespace hotpress::run
