#pragma once
// Small builders shared by the DEM tests.

#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/specimen/random.h"

#include <cstdint>
#include <vector>

namespace hotpress::dem::testing
{
  struct Ball
  {
    double x, y, z, r;
  };

  /// A specimen of the given balls; die_radius 0 means no walls.
  inline Specimen make_specimen(const std::vector<Ball> &balls, double die_radius = 0.0,
                                double bottom = 0.0, double top = 0.0)
  {
    Specimen s;
    for (const auto &b : balls)
      {
        s.x.push_back(b.x), s.y.push_back(b.y), s.z.push_back(b.z), s.radius.push_back(b.r);
      }
    s.die_radius = die_radius, s.bottom_z = bottom, s.top_z = top;
    return s;
  }

  /// Parameters for clean two-body tests: no damping, no friction, beta = 1e17.
  inline DemParameters frictionless_undamped()
  {
    DemParameters p;
    p.contact.damping_ratio            = 0.0;
    p.contact.friction                 = 0.0;
    p.contact.tangential_damping_ratio = 0.0;
    p.die_wall.friction = p.punch.friction = 0.0;
    p.sintering.enabled                = false;
    p.integration.threads              = 1;
    return p;
  }

  /// Total energy: kinetic (scaled masses) + contact elastic energy.
  inline double total_energy(const DemSystem &s)
  {
    const Measurements m = measure(s);
    return m.kinetic_energy + m.elastic_energy;
  }

  /// n spheres of radius 1.2..2.4 um at random in a box of width w (centred
  /// on the axis) and height h above z = 0 (a loose cloud for a die).
  inline std::vector<Ball> random_cloud(const int n, const std::uint64_t seed, const double w, const double h)
  {
    Random            rng(seed);
    std::vector<Ball> balls;
    for (int k = 0; k < n; ++k)
      balls.push_back({w * (rng.uniform() - 0.5), w * (rng.uniform() - 0.5), h * rng.uniform(),
                       1.2e-6 + 1.2e-6 * rng.uniform()});
    return balls;
  }
} // namespace hotpress::dem::testing
