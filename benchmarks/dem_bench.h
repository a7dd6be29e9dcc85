#pragma once
// `hotpress bench`: the speed of the DEM loop on packed specimens under load
// (benchmarks/dem_bench.cc). Linked into the executable; the command table
// of app/cli.cc dispatches to it.

#include "common/command_options.h"

namespace hotpress::bench
{
  /// Runs `hotpress bench` with the parsed options; returns the exit code.
  int command_bench(const CliOptions &o);
} // namespace hotpress::bench
