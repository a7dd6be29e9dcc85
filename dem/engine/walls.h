#pragma once
// The die: a cylindrical bore of radius R_w(t) about the z axis and two punch
// faces, planes z = z_bottom(t) and z = z_top(t) (docs/model.md §7). A wall is
// contact partner j with infinite radius and mass and a prescribed velocity
// (ARCHITECTURE.md 3; contact_kinematics.h). Any of the three may be absent
// (e.g. free sintering of two particles).
//
// Wall kinematics: the caller prescribes the velocities (the servo sets
// v_top; the die radius and its rate come from the bore expansion or the
// tooling, set before every step); DemSystem::step() moves the punch faces
// by their velocities at the end of the step, z += v dt. The die radius is
// not advanced by the engine: the caller sets it from the bore strain at
// each step's start time, and radius_rate is its rate over the step.

#include "dem/contact/contact_kinematics.h"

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
    /// Moves the punch faces over a step dt [s] by their velocities:
    /// z += v dt (walls.cc).
    void advance(double dt);
  };

  /// Wall @p w as contact partner of a particle at (x, y, z) of radius r:
  /// normal, overlap (-gap) and the wall's velocity at the contact.
  inline WallPartner wall_partner(const unsigned w, const DieWalls &walls, const double x,
                                  const double y, const double z, const double r)
  {
    if (w == die_wall)
      return bore_partner(x, y, r, walls.radius, walls.radius_rate);
    if (w == bottom_punch)
      return face_below(z, r, walls.z_bottom, walls.v_bottom);
    return face_above(z, r, walls.z_top, walls.v_top);
  }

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
