#pragma once
// A specimen: particle centres and reference radii (at T0) in a cylindrical
// die, as made by the specimen generator and reused by every run
// (docs/model.md §2). File format: CSV with '#'-comment metadata lines
//   # hotpress specimen v1
//   # die_radius_m = ..., bottom_z_m = ..., top_z_m = ...
//   # any provenance lines
//   x_m,y_m,z_m,radius_m
// written with 17 significant digits so that a file round-trips exactly.

#include <string>
#include <vector>

namespace hotpress::dem
{
  struct Specimen
  {
    std::vector<double> x, y, z, radius; ///< [m], radius at T0
    double die_radius = 0.0;             ///< [m] (0: no die)
    double bottom_z   = 0.0;             ///< lower punch face [m]
    double top_z      = 0.0;             ///< upper punch face [m]
    std::vector<std::string> provenance; ///< how it was made

    std::size_t size() const { return x.size(); }
    /// Solid volume sum (4/3) pi r^3 [m^3].
    double solid_volume() const;
  };

  void     write_specimen(const std::string &filename, const Specimen &s);
  /// Throws std::runtime_error naming the file and what is wrong.
  Specimen read_specimen(const std::string &filename);
} // namespace hotpress::dem
