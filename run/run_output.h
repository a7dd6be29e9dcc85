#pragma once
// The output contract every run follows (README "Outputs"):
//   DIR/history.csv   one row per output interval, units in the column names
//   DIR/summary.json  the scene as parsed, versions, modules run, wall-clock
//                     time per phase, key results, model vs measurement
//   DIR/scene.prm     the scene as run, overrides applied
// An existing output directory is never overwritten silently: it must be
// empty, or --force is given and it holds an earlier hotpress run.

#include "common/csv.h"
#include "common/json_writer.h"

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace hotpress::run
{
  /// Checks that @p dir may be written (refusing a non-empty directory unless
  /// @p force and it holds a hotpress run) and creates it. Throws
  /// std::runtime_error with the reason.
  void prepare_output_directory(const std::string &dir, bool force);

  /// history.csv: the header (the column names with their units, from
  /// run/history_columns.h) and the rows, as they are given.
  class HistoryWriter
  {
  public:
    /// Opens the file and writes the header (or appends on resume).
    void open(const std::string &filename, const std::vector<std::string> &names, bool append = false);
    void write_row(const std::vector<std::string> &row);
    void flush() { out_.flush(); }
    bool is_open() const { return out_.is_open(); }
    /// Rows written to the file.
    std::size_t rows_written() const { return rows_; }
    /// After a resume: the rows the file already holds.
    void set_rows_written(const std::size_t n) { rows_ = n; }

  private:
    CsvWriter   out_;
    std::size_t rows_ = 0;
  };

  /// Wall-clock time per named phase (summary.json "wall_time_s").
  class PhaseTimer
  {
  public:
    class Scope
    {
    public:
      Scope(PhaseTimer &t, std::string name);
      ~Scope();

    private:
      PhaseTimer                            &timer_;
      std::string                            name_;
      std::chrono::steady_clock::time_point  start_;
    };
    Scope scope(const std::string &name) { return Scope(*this, name); }
    void  add(const std::string &name, double seconds);
    const std::vector<std::pair<std::string, double>> &phases() const { return phases_; }
    double total() const;
    Json   json() const;

  private:
    std::vector<std::pair<std::string, double>> phases_;
  };

  /// Program and library versions for summary.json.
  Json version_info();

  /// Writes @p text to @p filename (throws on failure).
  void write_text_file(const std::string &filename, const std::string &text);
} // namespace hotpress::run
