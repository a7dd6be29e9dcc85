#pragma once
// The evolving state of a process run besides the DEM system, the schedule,
// the servo and the measured comparison (run/process_run.cc): plain,
// copyable values, so that a coupling interval can be tried and committed
// (iterated scheme) and a run checkpointed (run/checkpoint.h).

#include "coupling/tooling.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace hotpress::run
{
  /// The state of the coupling interface between two exchanges: the bore
  /// strain at the last exchange (t0, e0) and the one predicted or
  /// converged for the next (t1, e1); the DEM die radius is interpolated.
  struct BoreStrainInterpolation
  {
    double t0 = 0.0, e0 = 0.0, t1 = 1.0, e1 = 0.0;
    double at(const double t) const
    {
      if (t1 <= t0)
        return e1;
      const double s = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
      return e0 + s * (e1 - e0);
    }
  };

  /// Time averages of the powder's wall stresses over a coupling interval.
  struct LoadAccumulator
  {
    double radial = 0, shear = 0, axial = 0, time = 0;
    void   add(const dem::DemSystem &s, const double height, const double dt)
    {
      const auto &w = s.walls();
      const auto &r = s.reactions();
      const double band = 2.0 * M_PI * w.radius * height;
      radial += dt * r.normal_force[dem::die_wall] / band;
      shear += dt * r.die_axial_friction / band;
      axial += dt * r.normal_force[dem::top_punch] / w.face_area();
      time += dt;
    }
    void reset() { *this = LoadAccumulator{}; }
  };

  /// What a checkpoint holds besides the snapshot of the run.
  struct CheckpointExtras
  {
    double        next_vtk = 0.0, last_vtk_time = -INFINITY;
    std::uint64_t history_bytes = 0, history_rows = 0;
    auto          tie() { return std::tie(next_vtk, last_vtk_time, history_bytes, history_rows); }
  };

  /// Everything of a run that evolves besides the DEM system, the
  /// schedule, the servo and the measured comparison: copyable, so that a
  /// coupling interval can be tried and committed (iterated scheme) and a
  /// run checkpointed.
  struct RunState
  {
    double        t = 0.0, dt = 0.0, last_row_time = 0.0, densification_rate = 0.0;
    double        next_history = 0.0;
    std::uint64_t steps   = 0;
    bool          at_rest = false;
    dem::Measurements current;
    // coupling
    BoreStrainInterpolation bore;
    LoadAccumulator         loads;
    coupling::ToolingState            tooling_state;
    coupling::PowderLoads             last_loads;
    double   next_exchange = 0.0, balance_error = 0.0, last_residual = 0.0;
    unsigned exchanges = 0, last_iterations = 1, max_iterations_used = 0;
    unsigned unconverged_intervals = 0;
    // results
    double max_rate = 0.0, rho_at_max_rate = 0.0, t_max_rate = 0.0, T_max_rate = 0.0;
    double max_energy_ratio = 0.0;
    double worst_pressure_ratio = -1.0, worst_pressure_time = 0.0; ///< < 0: held throughout
    double worst_dynamic_ratio = 0.0, worst_dynamic_time = 0.0;
    bool   dynamic_without_load = false;
    unsigned dynamic_rows = 0;
    bool   stopped_early = false;
    std::vector<std::string> stages; ///< JSON text of each stage's end
    std::vector<std::string> warnings;
    double next_checkpoint = 0.0; ///< [s]
    bool   interrupted     = false; ///< stopped by SIGINT/SIGTERM (a checkpoint was written)
    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie()
    {
      return std::tie(t, dt, last_row_time, densification_rate, next_history, steps, at_rest,
                      current, bore, loads, tooling_state, last_loads, next_exchange,
                      balance_error, last_residual, exchanges, last_iterations,
                      max_iterations_used, unconverged_intervals, max_rate, rho_at_max_rate,
                      t_max_rate, T_max_rate, max_energy_ratio, worst_pressure_ratio,
                      worst_pressure_time, worst_dynamic_ratio, worst_dynamic_time,
                      dynamic_without_load, dynamic_rows, stopped_early, stages, warnings,
                      next_checkpoint, interrupted);
    }
  };
} // namespace hotpress::run
