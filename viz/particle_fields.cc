#include "viz/particle_fields.h"

#include <algorithm>
#include <cmath>

namespace hotpress::viz
{
  namespace
  {
    /// sigma += w n (x) n, in the order xx, yy, zz, xy, yz, xz.
    void add_dyad(SymmetricTensor &sigma, const double w, const double nx, const double ny,
                  const double nz)
    {
      sigma[0] += w * nx * nx, sigma[1] += w * ny * ny, sigma[2] += w * nz * nz;
      sigma[3] += w * nx * ny, sigma[4] += w * ny * nz, sigma[5] += w * nx * nz;
    }
  } // namespace

  ContactNetwork contact_network(const dem::DemSystem &system)
  {
    const dem::ParticleStore &P = system.particles();
    const dem::PairContacts  &C = system.pairs();
    const double              s = system.radius_scale();
    const bool has_maxwell      = !C.maxwell.empty();
    const bool has_forces       = C.fn.size() == C.size(); // before the first step: no forces yet
    ContactNetwork net;
    for (std::size_t k = 0; k < C.size(); ++k)
      {
        const bool bonded = has_maxwell && (C.flags[k] & dem::PairContacts::bonded);
        const bool broken = has_maxwell && (C.flags[k] & dem::PairContacts::broken);
        const std::uint32_t i = C.i[k], j = C.j[k];
        if (!bonded)
          {
            // the Kelvin-Voigt overlap, about the kept viscous offset for a broken bond
            const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], dz = P.z[j] - P.z[i];
            const double delta = P.r[i] + P.r[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
            const double d_kv =
              broken ? dem::MaxwellSintering::broken_bond_overlap(C.maxwell.get(k), delta, s) : delta;
            if (!(d_kv > 0.0))
              continue;
          }
        // rbar = 2 r_i r_j/(r_i + r_j) = 2 R*; neck and R* both stored at T0
        const double rbar_ref = 2.0 * C.sqrt_R0[k] * C.sqrt_R0[k];
        const double a_ref    = bonded ? C.maxwell.neck[k] : 0.0;
        net.i.push_back(i);
        net.j.push_back(j);
        net.normal_force.push_back(has_forces ? C.fn[k] : 0.0);
        net.neck_radius.push_back(a_ref * s); // the neck expands with the particles
        net.neck_ratio.push_back(rbar_ref > 0.0 ? a_ref / rbar_ref : 0.0);
        net.bonded.push_back(bonded ? 1 : 0);
        net.broken.push_back(broken ? 1 : 0);
      }
    return net;
  }

  ParticleFields particle_fields(const dem::DemSystem &system, const ContactNetwork &contacts,
                                 const bool with_stress)
  {
    const dem::ParticleStore &P = system.particles();
    const std::size_t         n = P.size();
    ParticleFields            f;
    if (with_stress)
      f.stress.assign(n, SymmetricTensor{});
    f.coordination.assign(n, 0);
    f.bonded.assign(n, 0);
    f.neck_ratio.assign(n, 0.0);
    f.wall_contacts.assign(n, 0);

    // pairs: l_i F_n n (x) n on i, l_j F_n n (x) n on j (n from i to j; (-n)(x)(-n) = n (x) n)
    for (std::size_t c = 0; c < contacts.size(); ++c)
      {
        const std::uint32_t i = contacts.i[c], j = contacts.j[c];
        const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], dz = P.z[j] - P.z[i];
        const double d  = std::sqrt(dx * dx + dy * dy + dz * dz);
        ++f.coordination[i], ++f.coordination[j];
        if (contacts.bonded[c])
          {
            ++f.bonded[i], ++f.bonded[j];
            f.neck_ratio[i] += contacts.neck_ratio[c];
            f.neck_ratio[j] += contacts.neck_ratio[c];
          }
        const double Fn = contacts.normal_force[c];
        if (!with_stress || !(d > 0.0) || Fn == 0.0)
          continue;
        const double nx = dx / d, ny = dy / d, nz = dz / d;
        const double ri = P.r[i], rj = P.r[j];
        const double li = 0.5 * (d + (ri - rj) * (ri + rj) / d); // to the radical plane
        const double lj = d - li;
        add_dyad(f.stress[i], li * Fn, nx, ny, nz);
        add_dyad(f.stress[j], lj * Fn, nx, ny, nz);
      }

    // walls: partner j with infinite radius; normal from the particle to the wall
    const dem::DieWalls &W = system.walls();
    for (unsigned w = 0; w < dem::n_walls; ++w)
      {
        const dem::WallContacts &C = system.wall_contacts(w);
        if (!W.present[w] || C.fn.size() != C.size() || C.touching.size() != C.size())
          continue;
        for (std::size_t k = 0; k < C.size(); ++k)
          {
            const double Fn = C.fn[k];
            if (!(Fn > 0.0) && !C.touching[k])
              continue;
            const std::uint32_t p = C.p[k];
            double nx = 0.0, ny = 0.0, nz = 0.0, delta = 0.0;
            if (w == dem::die_wall)
              {
                const double rho = std::hypot(P.x[p], P.y[p]);
                delta            = rho + P.r[p] - W.radius;
                if (rho > 0.0)
                  nx = P.x[p] / rho, ny = P.y[p] / rho;
                else
                  nx = 1.0;
              }
            else if (w == dem::bottom_punch)
              delta = W.z_bottom - (P.z[p] - P.r[p]), nz = -1.0;
            else
              delta = P.z[p] + P.r[p] - W.z_top, nz = 1.0;
            ++f.wall_contacts[p];
            if (!with_stress)
              continue;
            // lever arm r - delta (the wall may have moved on by a step since the forces)
            add_dyad(f.stress[p], (P.r[p] - std::max(delta, 0.0)) * Fn, nx, ny, nz);
          }
      }

    for (std::size_t p = 0; p < n; ++p)
      {
        const double V = 4.0 / 3.0 * M_PI * P.r[p] * P.r[p] * P.r[p];
        if (with_stress)
          for (double &v : f.stress[p])
            v /= V;
        if (f.bonded[p] > 0)
          f.neck_ratio[p] /= double(f.bonded[p]);
      }
    return f;
  }
} // namespace hotpress::viz
