#include "dem/specimen/specimen.h"

#include "common/csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace hotpress::dem
{
  double Specimen::solid_volume() const
  {
    double v = 0.0;
    for (const double r : radius)
      v += (4.0 / 3.0) * M_PI * r * r * r;
    return v;
  }

  void write_specimen(const std::string &filename, const Specimen &s)
  {
    std::ofstream out(filename);
    if (!out)
      throw std::runtime_error(filename + ": cannot open for writing");
    char buf[160];
    out << "# hotpress specimen v1\n";
    std::snprintf(buf, sizeof buf, "# die_radius_m = %.17g\n# bottom_z_m = %.17g\n# top_z_m = %.17g\n",
                  s.die_radius, s.bottom_z, s.top_z);
    out << buf;
    out << "# particles = " << s.size() << "\n";
    for (const auto &line : s.provenance)
      out << "# " << line << "\n";
    out << "x_m,y_m,z_m,radius_m\n";
    for (std::size_t k = 0; k < s.size(); ++k)
      {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g\n", s.x[k], s.y[k], s.z[k],
                      s.radius[k]);
        out << buf;
      }
    if (!out)
      throw std::runtime_error(filename + ": write failed");
  }

  Specimen read_specimen(const std::string &filename)
  {
    const CsvTable t = read_csv(filename);
    if (t.comments.empty() || t.comments.front() != "hotpress specimen v1")
      throw std::runtime_error(filename + ": not a hotpress specimen file (first line must be "
                                          "'# hotpress specimen v1')");
    Specimen s;
    bool     have_radius = false, have_bottom = false, have_top = false;
    for (const auto &c : t.comments)
      {
        const auto eq = c.find('=');
        if (eq == std::string::npos)
          {
            s.provenance.push_back(c);
            continue;
          }
        std::string key = c.substr(0, eq);
        key.erase(key.find_last_not_of(' ') + 1);
        const std::string value = c.substr(eq + 1);
        if (key == "die_radius_m")
          s.die_radius = parse_double(value, filename + ": die_radius_m"), have_radius = true;
        else if (key == "bottom_z_m")
          s.bottom_z = parse_double(value, filename + ": bottom_z_m"), have_bottom = true;
        else if (key == "top_z_m")
          s.top_z = parse_double(value, filename + ": top_z_m"), have_top = true;
        else if (key != "particles")
          s.provenance.push_back(c);
      }
    if (!have_radius || !have_bottom || !have_top)
      throw std::runtime_error(filename +
                               ": metadata die_radius_m, bottom_z_m and top_z_m are required");
    s.x      = t.numeric_column("x_m");
    s.y      = t.numeric_column("y_m");
    s.z      = t.numeric_column("z_m");
    s.radius = t.numeric_column("radius_m");
    for (std::size_t k = 0; k < s.size(); ++k)
      if (!(s.radius[k] > 0.0))
        throw std::runtime_error(filename + ": particle " + std::to_string(k + 1) +
                                 " has radius " + std::to_string(s.radius[k]) + " m (must be > 0)");
    if (s.size() == 0)
      throw std::runtime_error(filename + ": no particles");
    return s;
  }
} // namespace hotpress::dem
