#pragma once
// gnuplot, found at run time and run as a child process on a script file.
// Plots are optional output: nothing here throws for a missing or failing
// gnuplot; callers get a result to report.

#include <optional>
#include <string>

namespace hotpress::viz
{
  class Gnuplot
  {
  public:
    /// The executable: $HOTPRESS_GNUPLOT if set (a path or a name searched on
    /// PATH), else "gnuplot" on PATH; nullopt if there is none.
    static std::optional<Gnuplot> find();

    /// The message for a missing gnuplot (what to install, what to set).
    static std::string not_found_message();

    struct Result
    {
      bool        ok = false;
      int         exit_code = -1;
      std::string errors; ///< what gnuplot wrote to stderr
    };

    /// Runs `gnuplot SCRIPT` in @p working_directory (empty: the current
    /// one) with stdin and stdout on /dev/null; waits for it.
    Result run(const std::string &script_file, const std::string &working_directory = "") const;

    /// Whether this gnuplot has the pngcairo terminal (a run of
    /// `gnuplot -e "set terminal pngcairo"`).
    bool has_pngcairo() const;

    const std::string &executable() const { return executable_; }

  private:
    explicit Gnuplot(std::string executable) : executable_(std::move(executable)) {}
    Result run_arguments(const char *const *argv, const std::string &working_directory) const;
    std::string executable_;
  };

  /// @p text as a gnuplot single-quoted string literal ('' escapes a quote).
  std::string gnuplot_quote(const std::string &text);
} // namespace hotpress::viz
