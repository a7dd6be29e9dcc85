#pragma once
// The `hotpress` commands. Each command is a row of one table (name, one-line
// summary, usage and help text, handler) that drives both dispatch and the
// help output, so the two cannot drift apart.

#include "common/command_options.h"

#include <functional>
#include <string>
#include <vector>

namespace hotpress::app
{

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
  int command_study(const CliOptions &o);
} // namespace hotpress::app
