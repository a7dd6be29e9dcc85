#pragma once
// The parsed command line of one `hotpress` command (app/cli.cc parses it):
// shared by the commands in app/ and the benchmarks linked into the
// executable (benchmarks/dem_bench.cc), so that neither depends on the other.

#include <string>
#include <utility>
#include <vector>

namespace hotpress
{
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
    /// Value of an extra --key (@p fallback if absent).
    std::string get(const std::string &key, const std::string &fallback = "") const
    {
      for (const auto &[k, v] : extra)
        if (k == key)
          return v;
      return fallback;
    }
  };
} // namespace hotpress
