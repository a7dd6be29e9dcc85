#pragma once
// Progress of long runs: stage, simulated time, percentage and estimated
// wall time left, at a wall-clock interval. On a terminal the line is
// rewritten in place; otherwise (a log, CI) each report is a plain line.

#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace hotpress::run
{
  class Progress
  {
  public:
    Progress(double interval_s, bool quiet = false)
      : interval_(interval_s), quiet_(quiet), tty_(isatty(fileno(stdout)) != 0),
        start_(std::chrono::steady_clock::now()), last_(start_)
    {}

    /// Reports if the interval has passed (or @p force).
    void report(const std::string &stage, double sim_time_s, double fraction,
                const std::string &extra = "", bool force = false)
    {
      if (quiet_)
        return;
      const auto   now     = std::chrono::steady_clock::now();
      const double since   = std::chrono::duration<double>(now - last_).count();
      if (!force && since < interval_)
        return;
      last_ = now;
      const double elapsed = std::chrono::duration<double>(now - start_).count();
      const double f       = std::min(std::max(fraction, 0.0), 1.0);
      const double left    = f > 1e-6 ? elapsed * (1.0 - f) / f : 0.0;
      std::printf("%s[%-9s] t = %9.1f min  %5.1f %%  elapsed %6.0f s  left ~%6.0f s  %s%s",
                  tty_ ? "\r" : "", stage.c_str(), sim_time_s / 60.0, 100.0 * f, elapsed, left,
                  extra.c_str(), tty_ ? "\033[K" : "\n");
      std::fflush(stdout);
    }
    /// Ends an in-place line on a terminal.
    void finish()
    {
      if (!quiet_ && tty_)
        std::printf("\n");
    }
    double elapsed() const
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    double interval_;
    bool   quiet_, tty_;
    std::chrono::steady_clock::time_point start_, last_;
  };
} // namespace hotpress::run
