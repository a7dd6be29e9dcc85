#pragma once
// What is measured (docs/model.md §8): density, shrinkage, stresses, coordination,
// necks, energies. Computed on demand (at output intervals), never per step.
//
// Two densities (docs/model.md §8):
//  * envelope_relative_density, the reference's bulk density:
//    V = pi R_x R_y H, R_x = (max(x + r) - min(x - r))/2 (likewise y, and H
//    along z): the bulk radii and height of the particles' envelope;
//    rho_env = (M / V) / rho_theo(T), M the real total mass,
//    rho_theo(T) = rho_theo0 / (1 + alpha dT)^3. It includes the porous layer
//    along the walls and counts overlap lenses twice.
//  * relative_density, the measure to compare with a measured compact: the
//    solid fraction of the wall-free core, a margin inside the die wall and
//    the punches, each lens counted once (core_region.h). Without a die (or
//    when the margin leaves no core) it is the envelope density.

#include "dem/engine/dem_system.h"

namespace hotpress::dem
{
  struct Measurements
  {
    double time_s = 0.0, temperature_K = 0.0;
    double radius_x = 0.0, radius_y = 0.0, height = 0.0, volume = 0.0; ///< [m], [m^3]
    double relative_density = 0.0; ///< solid fraction of the wall-free core (see above)
    double envelope_relative_density = 0.0; ///< the reference's envelope density
    bool   core_density = false;   ///< relative_density is the core's (false: the envelope's)
    double core_radius = 0.0, core_height = 0.0; ///< the core region [m]
    double mean_growth = 0.0;      ///< mean radius growth g - 1 (mass conservation) [-]
    double solid_volume_error = 0.0; ///< solid volume / volume of the mass - 1 [-]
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

  struct MeasureOptions
  {
    /// Margin of the core region from the die wall and the punch faces [m];
    /// < 0: the largest particle radius.
    double core_margin = -1.0;
    /// false: energies, contacts and punch stresses only (no envelope, core
    /// density, solid volume, die stresses or neck statistics: those fields
    /// stay 0), for the quasi-static checks of the run loop
    bool geometry = true;
  };

  Measurements measure(const DemSystem &system, const MeasureOptions &options = {});

  /// Kinetic over elastic energy (Measurements::energy_ratio) alone.
  double energy_ratio(const DemSystem &system);

  /// Relative density of a particle set (helper for generators/tests).
  double relative_density(const DemSystem &system, double *volume = nullptr);
} // namespace hotpress::dem
