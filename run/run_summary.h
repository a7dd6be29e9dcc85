#pragma once
// The results of a run for summary.json, and the diagnostics: what a run
// gathers on the way (RunStatistics, run/run_state.h) and what it concludes
// from it, as functions of plain values (testable without a run).

#include "common/json_writer.h"
#include "coupling/process_schedule.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "run/run_state.h"

#include <cmath>
#include <string>
#include <vector>

namespace hotpress::run
{
  /// One history row as the statistics see it.
  struct RowInstant
  {
    double                   t = 0.0;           ///< [s]
    coupling::Stage          stage = coupling::Stage::loading;
    double                   temperature = 0.0; ///< prescribed T(t) [K]
    double                   target = 0.0;      ///< prescribed punch stress p(t) [Pa]
    const dem::Measurements &m;                 ///< measured at the row
    double                   densification_rate = 0.0; ///< [1/s]
    bool                     has_die = false;
  };

  /// Updates @p stats with a history row: the highest densification rate
  /// after loading, the highest kinetic/elastic energy ratio after loading,
  /// the lowest punch stress against the target while it is held, and the
  /// worst non-quasi-static stretch (kinetic above elastic energy in 3 rows
  /// running).
  void record_row(RunStatistics &stats, const RowInstant &row);

  /// Warnings for what the run did not do as asked (summary.json and the
  /// console), from the statistics of a particle run.
  std::vector<std::string> diagnostics(const RunStatistics &stats);

  /// The end of a stage for summary.json "stages" (JSON text).
  std::string stage_end_json(coupling::Stage ended, double t, const dem::Measurements &m, double T);
  /// The warning when heating starts although the packing is not at rest
  /// (kinetic/elastic energy ratio @p energy_ratio).
  std::string not_at_rest_warning(double energy_ratio);

  /// What summary.json "results" is made of.
  struct SummaryInputs
  {
    SummaryInputs(const LoopState &l, const InterfaceState &i, const RunStatistics &s)
      : loop(l), interface(i), stats(s)
    {}
    const LoopState      &loop;
    const InterfaceState &interface;
    const RunStatistics  &stats;
    // particle runs (reference null: a tooling-only run)
    const dem::Measurements *reference = nullptr; ///< the initial state
    double                   mass_relative_change = 0.0; ///< m/m0 - 1
    double                   heating_start = NAN;        ///< [s]
    dem::DemCounters         counters;
    int                      threads = 0;
    // runs with a tooling model
    bool tooling  = false;
    bool iterated = false; ///< the iterated coupling scheme
  };

  /// summary.json "results".
  Json results_json(const SummaryInputs &in);
} // namespace hotpress::run
