#pragma once
// The columns of history.csv (README "Outputs"): the one place where a
// column is named (with its unit) and computed. Renaming or adding a column
// is a change of history_columns.cc alone.
//
// Which columns a run has depends on what it builds (HistoryContent):
//   tooling only   time, stage, temperature, target stress, the prescribed
//                  bore stresses, the tooling state;
//   particles      time, stage, temperature, stresses, density, shrinkage,
//                  contacts, necks, energy ratio, step; two particles: also
//                  centre distance and neck radius; coupled: also the
//                  tooling state and the interface iteration.

#include "coupling/process_schedule.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "run/run_state.h"

#include <functional>
#include <string>
#include <vector>

namespace hotpress::run
{
  /// Which columns a run writes.
  struct HistoryContent
  {
    bool particles     = true;  ///< false: a tooling-only run
    bool two_particles = false; ///< centre distance and neck radius of a pair
    bool coupled       = false; ///< the tooling state and the interface of a coupled run
  };

  /// What a row reads: the run's state at the row's time.
  struct HistoryRowSource
  {
    const LoopState                 &loop;
    const InterfaceState            &interface;
    const coupling::ProcessSchedule &schedule;
    const dem::DemSystem            *dem = nullptr;   ///< null in tooling-only runs
    const dem::Measurements         *reference = nullptr; ///< the initial state (phi = now/initial)
    double                           z_top0    = 0.0; ///< initial upper punch position [m]
    bool                             has_die   = false;
    double                           wall_time = 0.0; ///< [s] since the run began
  };

  /// A column: its name with the unit, and its value in a row.
  struct HistoryColumn
  {
    std::string                                         name;
    std::function<std::string(const HistoryRowSource &)> value;
  };

  /// The columns of a run, in file order.
  class HistoryTable
  {
  public:
    explicit HistoryTable(const HistoryContent &content);
    std::vector<std::string> names() const;
    /// The row of @p source, formatted as history.csv has it.
    std::vector<std::string> row(const HistoryRowSource &source) const;
    const std::vector<HistoryColumn> &columns() const { return columns_; }

  private:
    std::vector<HistoryColumn> columns_;
  };
} // namespace hotpress::run
