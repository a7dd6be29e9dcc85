#pragma once
// The evolving state of a process run besides the DEM system, the schedule,
// the servo and the measured comparison, split by who owns it:
//   LoopState       the time loop: time, step, what is due next, the
//                   measurements of the last history row;
//   InterfaceState  the coupling interface between exchanges: bore strain,
//                   the loads accumulating for the next exchange, what the
//                   tooling returned at the last;
//   RunStatistics   results gathered on the way for summary.json and the
//                   warnings.
// Plain, copyable values, so that a coupling interval can be tried and
// committed (iterated scheme) and a run checkpointed (run/checkpoint.h: each
// tie() is the io list of its struct).

#include "coupling/interface_maps.h"
#include "coupling/tooling.h"
#include "dem/engine/measurements.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace hotpress::run
{
  /// What the time loop owns.
  struct LoopState
  {
    double        t = 0.0, dt = 0.0; ///< [s]
    std::uint64_t steps = 0;
    bool          at_rest = false;         ///< the loading hold may end
    double        next_history = 0.0;      ///< [s]
    double        next_checkpoint = 0.0;   ///< [s]
    bool          stopped_early = false;   ///< Run/stop time, or the measured instants are complete
    bool          interrupted   = false;   ///< stopped by SIGINT/SIGTERM (a checkpoint was written)
    dem::Measurements current;             ///< at the last history row
    double        last_row_time = 0.0, densification_rate = 0.0; ///< [s], [1/s]
    double        settling_gravity = 0.0; ///< the specimen's body force at t = 0, faded out while loading [m/s^2]
    double        peak_diffusivity = 0.0; ///< largest D_eff of the run so far (slow-flow mass scaling) [m^3/s]
    double        slow_flow_limit  = 1.0; ///< the quasi-static guard's bound on beta/beta0 [-]
    std::uint64_t slow_flow_updates = 0;  ///< updates of the slow-flow mass scaling so far
    auto tie()
    {
      return std::tie(t, dt, steps, at_rest, next_history, next_checkpoint, stopped_early, interrupted,
                      current, last_row_time, densification_rate, settling_gravity, peak_diffusivity,
                      slow_flow_limit, slow_flow_updates);
    }
  };

  /// What the coupling interface owns between exchanges.
  struct InterfaceState
  {
    coupling::BoreStrainInterpolation bore;
    coupling::WallLoadAccumulator     loads;         ///< of the interval running now
    coupling::ToolingState            tooling_state; ///< of the last exchange
    coupling::PowderLoads             last_loads;    ///< of the last exchange
    double   next_exchange = 0.0;     ///< [s]
    unsigned exchanges = 0;
    unsigned last_iterations = 1;     ///< of the last interval (iterated scheme)
    double   last_residual = 0.0;     ///< of the last interval (iterated scheme)
    auto tie()
    {
      return std::tie(bore, loads, tooling_state, last_loads, next_exchange, exchanges, last_iterations,
                      last_residual);
    }
  };

  /// Results gathered on the way (summary.json, the warnings).
  struct RunStatistics
  {
    double max_rate = 0.0, rho_at_max_rate = 0.0, t_max_rate = 0.0, T_max_rate = 0.0;
    double max_energy_ratio = 0.0;
    double worst_pressure_ratio = -1.0, worst_pressure_time = 0.0; ///< < 0: held throughout
    double worst_dynamic_ratio = 0.0, worst_dynamic_time = 0.0;
    bool   dynamic_without_load = false;
    unsigned dynamic_rows = 0;
    double   balance_error = 0.0; ///< worst relative interface balance error
    unsigned max_iterations_used = 0, unconverged_intervals = 0;
    std::vector<std::string> stages; ///< JSON text of each stage's end
    std::vector<std::string> warnings;
    auto tie()
    {
      return std::tie(max_rate, rho_at_max_rate, t_max_rate, T_max_rate, max_energy_ratio,
                      worst_pressure_ratio, worst_pressure_time, worst_dynamic_ratio, worst_dynamic_time,
                      dynamic_without_load, dynamic_rows, balance_error, max_iterations_used,
                      unconverged_intervals, stages, warnings);
    }
  };

  /// The three together: what a trial restores and a checkpoint holds.
  struct RunState
  {
    LoopState      loop;
    InterfaceState interface;
    RunStatistics  stats;
    auto           tie() { return std::tie(loop, interface, stats); }
  };
} // namespace hotpress::run
