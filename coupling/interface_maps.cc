#include "coupling/interface_maps.h"

namespace hotpress::coupling
{
  PowderLoads powder_loads(const WallLoadAccumulator &interval, const double T, const double H_real0,
                           const double H, const double H0)
  {
    PowderLoads l;
    l.temperature = T;
    if (interval.time > 0.0)
      {
        // time averages over the interval: sigma = (integral of sigma dt) / T_interval
        l.radial_stress     = interval.radial / interval.time;
        l.wall_shear_stress = interval.shear / interval.time;
        l.axial_stress      = interval.axial / interval.time;
      }
    l.compact_height = real_compact_height(H_real0, H, H0);
    return l;
  }

  PowderLoads prescribed_powder_loads(const double T, const double p, const double K0, const double mu,
                                      const double H_real)
  {
    PowderLoads l;
    l.temperature       = T;
    l.axial_stress      = p;
    l.radial_stress     = K0 * l.axial_stress;      // sigma_r = K0 p
    l.wall_shear_stress = mu * l.radial_stress;     // tau = mu sigma_r
    l.compact_height    = H_real;
    return l;
  }

  double interface_balance_error(const PowderLoads &l, const ToolingState &ts)
  {
    if (!(ts.band_area > 0.0))
      return 0.0;
    // applied traction integral against sigma_r A_band
    const double expected = l.radial_stress * ts.band_area;
    const double err      = std::fabs(ts.interface_radial_force - expected);
    return expected != 0.0 ? err / std::fabs(expected) : err;
  }

  RigidDieBore::RigidDieBore(const RigidBoreExpansion kind, const fem::GraphiteProperties &graphite,
                             const double constant_cte, const double room_temperature)
    : kind_(kind), graphite_(graphite), cte_(constant_cte), room_temperature_(room_temperature)
  {}

  double RigidDieBore::strain(const double T) const
  {
    switch (kind_)
      {
        case RigidBoreExpansion::graphite: return graphite_free_strain(graphite_, T);
        case RigidBoreExpansion::constant: return cte_ * (T - room_temperature_); // eps = alpha (T - T_room)
        case RigidBoreExpansion::none: return 0.0;
      }
    return 0.0;
  }

  double graphite_free_strain(const fem::GraphiteProperties &g, const double T)
  {
    return fem::free_thermal_strain(g, T); // eps = alpha_mean(T) (T - T_ref)
  }
} // namespace hotpress::coupling
