#include "viz/display_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::viz
{
  DisplayFrame die_frame(const dem::DemSystem &system, const double compact_bottom_m,
                         const double bore_radius_m, const double compact_height_m)
  {
    if (!(bore_radius_m > 0.0) || !(compact_height_m > 0.0))
      throw std::invalid_argument("viz::die_frame: bore radius " + std::to_string(bore_radius_m) +
                                  " m and compact height " + std::to_string(compact_height_m) +
                                  " m must be positive");
    const dem::ParticleStore &P = system.particles();
    if (P.size() == 0)
      throw std::invalid_argument("viz::die_frame: the DEM system has no particles");
    // the particles' envelope, as dem::measure() takes it
    double z0 = INFINITY, z1 = -INFINITY, rho_max = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
      {
        z0      = std::min(z0, P.z[p] - P.r[p]);
        z1      = std::max(z1, P.z[p] + P.r[p]);
        rho_max = std::max(rho_max, std::hypot(P.x[p], P.y[p]) + P.r[p]);
      }
    const dem::DieWalls &W = system.walls();
    const double R_dem = W.present[dem::die_wall] && W.radius > 0.0 ? W.radius : rho_max;
    const double H_dem = z1 - z0;
    DisplayFrame f;
    f.die_axes = true;
    f.scale    = std::min(bore_radius_m / R_dem, compact_height_m / H_dem);
    // Y = Y_0 + S (z - z_min): subtract S z_min in the offset
    const double Y0 = compact_bottom_m + 0.5 * (compact_height_m - f.scale * H_dem);
    f.offset        = {0.0, Y0 - f.scale * z0, 0.0};
    return f;
  }
} // namespace hotpress::viz
