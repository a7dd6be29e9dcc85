#pragma once
// The `hotpress` commands. Each command is a row of one table (name, one-line
// summary, usage and help text, handler) that drives both dispatch and the
// help output, so the two cannot drift apart.

#include <functional>
#include <string>
#include <vector>

namespace hotpress::coupling
{
  /// Parsed command-line options shared by the commands.
  struct CliOptions
  {
    std::vector<std::string> positional;
    std::vector<std::string> overrides; ///< --set "Sub/entry=value"
    std::string              output;    ///< --output DIR
    bool                     force = false;
    bool                     quiet = false;
    bool                     help  = false;
    std::vector<std::string> vary;      ///< --vary "Sub/entry=a,b,c" (study)
    std::string              resume;    ///< --resume DIR
    std::vector<std::pair<std::string, std::string>> extra; ///< other --key value
    /// Value of an extra --key (empty if absent).
    std::string get(const std::string &key, const std::string &fallback = "") const;
  };

  struct Command
  {
    std::string name, summary, usage, help;
    std::function<int(const CliOptions &)> run;
  };

  /// The command table.
  const std::vector<Command> &commands();

  /// Entry point after MPI initialisation; returns the exit code.
  int cli_main(const std::vector<std::string> &args);

  // the command handlers (cli_*.cc)
  int command_run(const CliOptions &o);
  int command_check(const CliOptions &o);
  int command_params(const CliOptions &o);
  int command_material(const CliOptions &o);
  int command_generate(const CliOptions &o);
  int command_calibrate(const CliOptions &o);
  int command_plot(const CliOptions &o);
  int command_bench(const CliOptions &o);
  int command_study(const CliOptions &o);
} // namespace hotpress::coupling
