#include "dem/engine/measurements.h"

#include "dem/contact/contact_kinematics.h"
#include "dem/engine/core_region.h"
#include "dem/contact/kelvin_voigt.h"
#include "dem/contact/maxwell_sintering.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  namespace
  {
    struct Envelope
    {
      double rx, ry, h;
    };
    Envelope envelope(const ParticleStore &P)
    {
      double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, z0 = INFINITY,
             z1 = -INFINITY;
      for (std::size_t p = 0; p < P.size(); ++p)
        {
          x0 = std::min(x0, P.x[p] - P.r[p]), x1 = std::max(x1, P.x[p] + P.r[p]);
          y0 = std::min(y0, P.y[p] - P.r[p]), y1 = std::max(y1, P.y[p] + P.r[p]);
          z0 = std::min(z0, P.z[p] - P.r[p]), z1 = std::max(z1, P.z[p] + P.r[p]);
        }
      return {0.5 * (x1 - x0), 0.5 * (y1 - y0), z1 - z0};
    }
  } // namespace

  double relative_density(const DemSystem &system, double *volume)
  {
    const Envelope e = envelope(system.particles());
    const double   V = M_PI * e.rx * e.ry * e.h;
    if (volume)
      *volume = V;
    return system.particles().total_mass() / V /
           system.material().theoretical_density_at(system.temperature());
  }

  Measurements measure(const DemSystem &system, const MeasureOptions &options)
  {
    const ParticleStore &P = system.particles();
    const PairContacts  &C = system.pairs();
    Measurements         m;
    m.time_s        = system.time();
    m.temperature_K = system.temperature();
    const Envelope e = options.geometry ? envelope(P) : Envelope{};
    m.radius_x = e.rx, m.radius_y = e.ry, m.height = e.h;
    m.volume           = M_PI * e.rx * e.ry * e.h;
    if (options.geometry)
      {
        m.envelope_relative_density = relative_density(system);
        double margin = options.core_margin;
        if (margin < 0.0)
          margin = P.size() ? *std::max_element(P.r.begin(), P.r.end()) : 0.0;
        const CoreRegion core = core_region(system, margin);
        m.core_density        = !core.empty();
        m.relative_density    = m.core_density ? core_solid_fraction(system, core).fraction
                                               : m.envelope_relative_density;
        m.core_radius = core.radius, m.core_height = core.z_max - core.z_min;
        double g = 0.0;
        for (const double v : P.growth)
          g += v - 1.0;
        m.mean_growth        = P.size() ? g / double(P.size()) : 0.0;
        m.solid_volume_error = system.solid_volume() / system.mass_volume() - 1.0;
      }

    // kinetic energy (scaled masses) and finiteness
    for (std::size_t p = 0; p < P.size(); ++p)
      {
        const double v2 = P.vx[p] * P.vx[p] + P.vy[p] * P.vy[p] + P.vz[p] * P.vz[p];
        const double w2 = P.wx[p] * P.wx[p] + P.wy[p] * P.wy[p] + P.wz[p] * P.wz[p];
        m.kinetic_energy += 0.5 * v2 / P.inv_mass[p] + 0.5 * w2 / P.inv_inertia[p];
        m.max_speed = std::max(m.max_speed, std::sqrt(v2));
        for (const double v : {P.x[p], P.y[p], P.z[p], v2, w2, P.fx[p], P.fy[p], P.fz[p]})
          if (!std::isfinite(v))
            m.finite = false;
      }

    // contacts: coordination, bonds, necks, elastic energy
    const double E_star = system.pair_modulus();
    const double s      = system.radius_scale();
    std::vector<double> neck_ratios;
    for (std::size_t k = 0; k < C.size(); ++k)
      {
        const bool bonded = (C.flags[k] & PairContacts::bonded) && !C.maxwell.empty();
        const std::uint32_t i = C.i[k], j = C.j[k];
        const double        delta = pair_separation({P.x[i], P.y[i], P.z[i]}, P.r[i],
                                                    {P.x[j], P.y[j], P.z[j]}, P.r[j])
                               .overlap(); // r_i + r_j - d
        const double R_star = C.sqrt_R0[k] * C.sqrt_R0[k] * s;
        if (bonded)
          {
            const MaxwellState st = C.maxwell.get(k);
            ++m.contacts, ++m.bonded;
            if (st.capped)
              ++m.capped;
            if (options.geometry)
              neck_ratios.push_back(st.neck / (2.0 * C.sqrt_R0[k] * C.sqrt_R0[k])); // a / rbar (both at T0)
            // (2/5) |F_e delta_e| of the Maxwell spring
            m.elastic_energy += MaxwellSintering::spring_energy(E_star, std::sqrt(R_star), st.delta_e);
          }
        else
          {
            const bool   broken = (C.flags[k] & PairContacts::broken) && !C.maxwell.empty();
            const double d_kv =
              broken ? MaxwellSintering::broken_bond_overlap(C.maxwell.get(k), delta, s) : delta;
            if (d_kv > 0.0)
              {
                ++m.contacts;
                // (8/15) E* sqrt(R*) delta^{5/2} of the Hertz spring
                m.elastic_energy += KelvinVoigt::elastic_energy(E_star, R_star, d_kv);
              }
          }
      }
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &W = system.wall_contacts(w);
        for (std::size_t k = 0; k < W.size(); ++k)
          if (W.kn[k] > 0.0)
            {
              // the Hertz spring of a wall contact (R* = r), from its k_n = 2 E* sqrt(R* delta)
              m.elastic_energy += KelvinVoigt::elastic_energy_from_stiffness(
                system.wall_modulus(w), P.r[W.p[k]], W.kn[k]);
            }
      }
    m.coordination    = P.size() ? 2.0 * double(m.contacts) / double(P.size()) : 0.0;
    m.fraction_bonded = m.contacts ? double(m.bonded) / double(m.contacts) : 0.0;
    m.fraction_capped = m.bonded ? double(m.capped) / double(m.bonded) : 0.0;
    if (!neck_ratios.empty())
      {
        double sum = 0.0;
        for (const double v : neck_ratios)
          sum += v;
        m.mean_neck_ratio = sum / double(neck_ratios.size());
        // the quantiles by selection (the values a sort would put there)
        auto q = [&](double f) {
          const auto k = std::ptrdiff_t(std::min(neck_ratios.size() - 1, std::size_t(f * double(neck_ratios.size()))));
          std::nth_element(neck_ratios.begin(), neck_ratios.begin() + k, neck_ratios.end());
          return neck_ratios[std::size_t(k)];
        };
        m.neck_ratio_p10 = q(0.1), m.neck_ratio_p50 = q(0.5), m.neck_ratio_p90 = q(0.9);
      }
    m.energy_ratio = m.elastic_energy > 0.0 ? m.kinetic_energy / m.elastic_energy
                                            : (m.kinetic_energy > 0.0 ? INFINITY : 0.0);

    // wall stresses
    const DieWalls      &W = system.walls();
    const WallReactions &R = system.reactions();
    if (W.present[top_punch] && W.radius > 0.0)
      m.top_stress = R.normal_force[top_punch] / W.face_area();
    if (W.present[bottom_punch] && W.radius > 0.0)
      m.bottom_stress = R.normal_force[bottom_punch] / W.face_area();
    if (W.present[die_wall] && W.radius > 0.0 && options.geometry)
      {
        const double band = 2.0 * M_PI * W.radius * e.h; // bore area the compact touches
        m.radial_stress     = R.normal_force[die_wall] / band;
        m.wall_shear_stress = R.die_axial_friction / band;
      }
    return m;
  }

  double energy_ratio(const DemSystem &system)
  {
    MeasureOptions o;
    o.geometry = false;
    return measure(system, o).energy_ratio;
  }
} // namespace hotpress::dem
