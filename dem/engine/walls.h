#pragma once
// The die: a cylindrical bore of radius R_w(t) about the z axis and two punch
// faces, planes z = z_bottom(t) and z = z_top(t) (MODEL.md 7). A wall is
// contact partner j with infinite radius and mass and a prescribed velocity
// (ARCHITECTURE.md 3). Any of the three may be absent (e.g. free sintering of
// two particles).

#include <array>
#include <cmath>

namespace hotpress::dem
{
  enum WallId : unsigned
  {
    die_wall     = 0,
    bottom_punch = 1,
    top_punch    = 2
  };
  inline constexpr unsigned n_walls = 3;

  struct DieWalls
  {
    std::array<bool, n_walls> present{{true, true, true}};
    double radius      = 0.0; ///< R_w [m]
    double radius_rate = 0.0; ///< dR_w/dt [m/s]
    double z_bottom    = 0.0; ///< [m]
    double v_bottom    = 0.0; ///< [m/s]
    double z_top       = 0.0; ///< [m]
    double v_top       = 0.0; ///< [m/s]
    double face_area() const { return 3.14159265358979323846 * radius * radius; }
  };

  /// Reactions of the particles on the walls, summed once per step.
  struct WallReactions
  {
    std::array<double, n_walls>   normal_force{};  ///< sum of F_n on the wall [N] (compressive +)
    std::array<double, n_walls>   stiffness{};     ///< sum of contact k_n [N/m]
    std::array<unsigned, n_walls> contacts{};      ///< contacts with positive overlap
    double die_axial_friction = 0.0; ///< axial force of friction on the die bore, +: pulls down (-z) [N]
  };

  /// Elastic constants and friction of a wall (die bore or punch face) as a
  /// contact partner. A rigid wall (E = inf) adds nothing to 1/E*.
  struct WallMaterial
  {
    double youngs_modulus = INFINITY; ///< [Pa]
    double poisson_ratio  = 0.25;
    double friction       = 0.2;      ///< wall friction coefficient mu_w
    double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  };
} // namespace hotpress::dem
