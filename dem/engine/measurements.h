#pragma once
// What is measured (docs/model.md §8): density, shrinkage, stresses, coordination,
// necks, energies. Computed on demand (at output intervals), never per step.
//
//   V = pi R_x R_y H, R_x = (max(x + r) - min(x - r))/2 (likewise y, and H
//   along z): the bulk radii and height of the particles' envelope;
//   rho_rel = (M / V) / rho_theo(T), M the real total mass,
//   rho_theo(T) = rho_theo0 / (1 + alpha dT)^3.

#include "dem/engine/dem_system.h"

namespace hotpress::dem
{
  struct Measurements
  {
    double time_s = 0.0, temperature_K = 0.0;
    double radius_x = 0.0, radius_y = 0.0, height = 0.0, volume = 0.0; ///< [m], [m^3]
    double relative_density = 0.0;
    double coordination     = 0.0; ///< mean particle-particle contacts per particle
    std::size_t contacts    = 0;   ///< particle-particle contacts (overlap > 0 or bonded)
    std::size_t bonded      = 0;
    std::size_t capped      = 0;   ///< bonded contacts whose neck reached a_max
    double fraction_bonded  = 0.0; ///< bonded / contacts
    double fraction_capped  = 0.0; ///< capped / bonded
    double mean_neck_ratio  = 0.0; ///< mean a / rbar over bonded contacts
    double neck_ratio_p10 = 0.0, neck_ratio_p50 = 0.0, neck_ratio_p90 = 0.0;
    double kinetic_energy   = 0.0; ///< with scaled masses [J]
    double elastic_energy   = 0.0; ///< contact springs [J]
    double energy_ratio     = 0.0; ///< kinetic / elastic
    double top_stress = 0.0, bottom_stress = 0.0; ///< punch stresses [Pa], compressive +
    double radial_stress = 0.0;    ///< mean radial stress on the die bore [Pa]
    double wall_shear_stress = 0.0;///< mean friction stress on the bore, + pulls die down [Pa]
    double max_speed = 0.0;        ///< largest particle speed [m/s]
    bool   finite = true;          ///< no NaN/inf in positions, velocities, forces
  };

  Measurements measure(const DemSystem &system);

  /// Relative density of a particle set (helper for generators/tests).
  double relative_density(const DemSystem &system, double *volume = nullptr);
} // namespace hotpress::dem
