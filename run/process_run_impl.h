#pragma once
// The driver of one run (run/process_run.h), private to run/. Its concerns
// live in their own files:
//   process_run.cc       set-up, the output contract, summary.json, trial snapshots
//   step_loop.cc         the DEM loop and its eight named steps, history rows, checks
//   coupled_exchange.cc  the exchanges with the tooling (staggered, iterated)
//   tooling_loop.cc      the tooling-only loop
//   committed_output.cc  the run's own output sink: history rows, VTK, checkpoints
//   run_checkpoint.cc    the checkpoint payload and the resume
// and what can be tested apart from a run in pieces of their own:
//   history_columns.h (the columns of history.csv), run_summary.h (results
//   and diagnostics), run_state.h (the state), output_sink.h (trial outputs),
//   coupling/interface_maps.h (the maps across the interface).

#include "coupling/interface_maps.h"
#include "coupling/process_schedule.h"
#include "coupling/tooling.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/engine/pressure_servo.h"
#include "run/history_columns.h"
#include "run/measured_data.h"
#include "run/output_sink.h"
#include "run/process_run.h"
#include "run/progress.h"
#include "run/run_checkpoint.h"
#include "run/run_output.h"
#include "run/run_state.h"
#include "scene/scene.h"
#include "viz/run_visualization.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace hotpress::run
{
  /// Stops a run with a diagnostic naming the cause and what to change
  /// ("run stopped: <cause>. <change>"); the outputs written so far are kept.
  [[noreturn]] inline void stop_run(const std::string &cause, const std::string &change)
  {
    throw RunStopped("run stopped: " + cause + ". " + change);
  }

  class ProcessRun
  {
  public:
    ProcessRun(const scene::Scene &scene, const RunOptions &options);
    RunResult run();

  private:
    /// The run's own outputs: rows to history.csv, VTK snapshots and
    /// checkpoints when due (committed_output.cc).
    class CommittedSink final : public OutputSink
    {
    public:
      explicit CommittedSink(ProcessRun &run) : run_(run) {}
      void        history_row(std::vector<std::string> row) override;
      std::size_t history_rows() const override;
      void        vtk(bool force) override;
      bool        checkpoint() override;

    private:
      ProcessRun &run_;
    };

    // set-up and summary (process_run.cc)
    void     setup();
    void     setup_particles();
    void     start_loading();
    void     update_slow_flow_mass_scaling();
    /// 'equal-period mass scaling = below activation': on while no contact
    /// can flow, off from the last update before the activation temperature
    /// (docs/model.md section 6.6). Updated with the time step.
    void     update_equal_period();
    /// The temperature at the next time-step update, t + n_dt dt [K]: the
    /// look-ahead of the guards that act before T_act is reached.
    double   next_update_temperature() const;
    void     finish_summary();
    Snapshot snapshot() const;
    void     restore(const Snapshot &sn);
    bool     coupled() const { return scene_.run.mode == scene::RunMode::coupled; }

    // the DEM loop (step_loop.cc)
    void   particle_loop();
    bool   done() const;
    void   advance_until(double t_end, OutputSink &out);
    double die_radius(double t) const;
    void   on_stage_change(coupling::Stage before);
    void   quick_stability_check() const;
    void   history_row(OutputSink &out);
    HistoryRowSource row_source() const;

    // the exchanges with the tooling (coupled_exchange.cc)
    coupling::PowderLoads  interval_loads(double T, bool initial) const;
    coupling::ToolingState solve_tooling(const coupling::PowderLoads &l);
    /// Stops the run when an exchange's bore strain is beyond the small-strain
    /// tooling model ('Coupling/maximum bore strain').
    void check_bore_strain(const coupling::ToolingState &ts) const;
    void                   exchange(double t, bool initial);
    void                   iterated_interval();

    // the tooling-only loop (tooling_loop.cc)
    void tooling_loop();

    // outputs (committed_output.cc) and checkpoints (run_checkpoint.cc)
    void vtk_output(bool force);
    void write_checkpoint();
    bool checkpoint_point();
    void apply_checkpoint();

    const scene::Scene                     &scene_;
    RunOptions                              options_;
    coupling::ProcessSchedule               schedule_;
    dem::PressureServo                      servo_;
    Progress                                progress_;
    PhaseTimer                              timer_;
    std::optional<HistoryTable>             table_;
    HistoryWriter                           history_;
    CommittedSink                           out_{*this};
    Json                                    summary_;
    std::unique_ptr<dem::DemSystem>         dem_;
    std::unique_ptr<coupling::Tooling>      tooling_;
    std::optional<coupling::RigidDieBore>   rigid_bore_; ///< set unless coupled
    std::unique_ptr<MeasuredComparison>     measured_;
    std::unique_ptr<viz::RunVisualization>  vis_; ///< null unless Output/vtk = true
    OutputState                             outputs_; ///< the VTK schedule (history: at checkpoints)
    std::optional<ParsedCheckpoint>         parsed_;  ///< hotpress run --resume: read before set-up
    // fixed after set-up
    double            initial_mass_ = 0.0; ///< [kg] (scaled masses), for the conservation check
    double            stop_time_    = 0.0; ///< [s]; 0: none (Run/stop time, RunOptions::stop_time)
    dem::Measurements reference_;
    dem::MeasureOptions measure_options_; ///< the density's core margin (Output/density core margin)
    double            R0_ = 0.0, z_top0_ = 0.0;
    bool              has_die_ = false;
    // evolving
    RunState s_;
  };
} // namespace hotpress::run
