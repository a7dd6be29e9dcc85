// `hotpress snapshot DIR`: the standard picture of a run at an instant
// (viz/snapshot.h), rendered offscreen into a PNG.

#include "app/cli.h"
#include "common/csv.h"
#include "common/text.h"
#include "viz/snapshot.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace hotpress::app
{
  namespace
  {
    double parse_minutes(const std::string &text)
    {
      double v = -1.0;
      try
        {
          v = parse_double(text, "--time");
        }
      catch (const std::runtime_error &)
        {
        }
      if (!(v >= 0.0))
        throw std::invalid_argument("--time '" + text + "': a time in minutes >= 0 is needed");
      return v;
    }

    void parse_size(const std::string &text, int &width, int &height)
    {
      const auto parts = split(text, 'x');
      try
        {
          if (parts.size() == 2)
            {
              std::size_t a = 0, b = 0;
              width  = std::stoi(parts[0], &a);
              height = std::stoi(parts[1], &b);
              if (a == parts[0].size() && b == parts[1].size())
                return;
            }
        }
      catch (const std::exception &)
        {
        }
      throw std::invalid_argument("--size '" + text + "': WIDTHxHEIGHT in pixels is needed (e.g. 1600x900)");
    }
  } // namespace

  int command_snapshot(const CliOptions &o)
  {
    if (o.positional.size() != 1)
      throw std::invalid_argument("'hotpress snapshot' needs exactly one run directory (see --help)");
    viz::SnapshotRequest q;
    q.run_dir        = o.positional[0];
    q.output         = o.output;
    q.particle_field = o.get("field");
    q.tooling_field  = o.get("tooling-field");
    if (const std::string t = o.get("time"); !t.empty())
      q.time_min = parse_minutes(t);
    if (const std::string s = o.get("size"); !s.empty())
      parse_size(s, q.width, q.height);
    const viz::SnapshotResult r = viz::render_run_snapshot(q);
    if (!o.quiet)
      {
        for (const auto &n : r.notes)
          std::printf("note: %s\n", n.c_str());
        std::printf("snapshot at t = %.2f min -> %s\n", r.time_s / 60.0, r.file.c_str());
      }
    return 0;
  }
} // namespace hotpress::app
