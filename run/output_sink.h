#pragma once
// Where the time loops send their side effects: history rows, VTK snapshots,
// checkpoints. The loop is handed a sink explicitly and does not know whether
// it runs for real or as a trial of the iterated coupling:
//   the run's own sink (run/process_run_impl.h) writes rows, snapshots and
//   checkpoints when due;
//   a TrialSink keeps the rows until the trial is committed and drops VTK
//   snapshots and checkpoints (a trial's state is not a consistent point).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace hotpress::run
{
  class OutputSink
  {
  public:
    virtual ~OutputSink() = default;
    /// A history row (run/history_columns.h).
    virtual void history_row(std::vector<std::string> row) = 0;
    /// Rows so far, kept ones included.
    virtual std::size_t history_rows() const = 0;
    /// A VTK snapshot now if one is due (or @p force).
    virtual void vtk(bool force) = 0;
    /// A checkpoint if one is due or a stop was asked for; true if the run
    /// must stop now.
    virtual bool checkpoint() = 0;
  };

  /// A trial interval: its rows are kept (commit them with rows()), no VTK,
  /// no checkpoint.
  class TrialSink final : public OutputSink
  {
  public:
    /// @p committed_rows: the rows written before the trial.
    explicit TrialSink(const std::size_t committed_rows) : committed_(committed_rows) {}
    void history_row(std::vector<std::string> row) override { rows_.push_back(std::move(row)); }
    std::size_t history_rows() const override { return committed_ + rows_.size(); }
    void        vtk(bool) override {}
    bool        checkpoint() override { return false; }
    /// Forgets the rows of an earlier trial.
    void clear() { rows_.clear(); }
    const std::vector<std::vector<std::string>> &rows() const { return rows_; }

  private:
    std::size_t                           committed_;
    std::vector<std::vector<std::string>> rows_;
  };
} // namespace hotpress::run
