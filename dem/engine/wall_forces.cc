// DemSystem: the forces of the particle-wall contacts and the wall
// reactions. A wall is contact partner j with infinite radius and mass and a
// prescribed velocity (ARCHITECTURE.md 3): the same kinematics as a pair with
// R* = r_i, m* = m_i (contact_kinematics.h) and the same Kelvin-Voigt law
// (kelvin_voigt.h) with the wall's E*, G* and friction. Wall contacts never
// bond (docs/model.md §4).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  void DemSystem::compute_wall_kernel_shares(const double dt, const int t, const int T)
  {
    for (unsigned w = 0; w < n_walls; ++w)
      if (walls_.present[w] && wall_[w].size() > 0)
        {
          const ThreadShare s = thread_share(wall_[w].size(), t, T);
          compute_wall_kernel(w, dt, s.begin, s.end);
        }
  }

  void DemSystem::compute_wall_forces(const double dt)
  {
    const ParticleStore &Pp = particles_;
    if (parameters_.integration.vector_kernel)
      {
        // the same law on vector lanes (wall_kernel.cc); all walls in one region
        for_each_thread(threads_, [&](const int t, const int T) { compute_wall_kernel_shares(dt, t, T); });
        return;
      }
    for (unsigned w = 0; w < n_walls; ++w)
      {
        WallContacts &C = wall_[w];
        if (!walls_.present[w] || C.size() == 0)
          continue;
        const double      E_star = E_star_w_[w], G_star = G_star_w_[w];
        const KelvinVoigt law    = wall_law_[w];
        const DieWalls    W      = walls_;
        for_thread_shares(threads_, C.size(), [&](const std::size_t begin, const std::size_t end, int) {
          for (std::size_t k = begin; k < end; ++k)
            {
              const std::uint32_t p    = C.p[k];
              const double        r    = Pp.wall_radius(p); // r0 s: growth does not push into the tooling
              const WallPartner   wall = wall_partner(w, W, Pp.x[p], Pp.y[p], Pp.z[p], r);
              if (!(wall.delta > 0.0))
                {
                  C.touching[k] = 0;
                  C.sx[k] = C.sy[k] = C.sz[k] = 0.0;
                  C.fx[k] = C.fy[k] = C.fz[k] = C.tx[k] = C.ty[k] = C.tz[k] = 0.0;
                  C.fn[k] = C.kn[k] = C.ft_axial[k] = 0.0;
                  continue;
                }
              const ContactKinematics c = wall_kinematics(
                wall, r, {{Pp.vx[p], Pp.vy[p], Pp.vz[p]}, {Pp.wx[p], Pp.wy[p], Pp.wz[p]}});
              // the wall is partner j with infinite radius and mass: R* = r, m* = m
              const double m_star = 1.0 / Pp.inv_mass[p];
              const double a_H    = HertzNormal::contact_radius(r, c.delta); // sqrt(R* delta)
              Vec3d        spring{C.sx[k], C.sy[k], C.sz[k]};
              const KelvinVoigt::Force f =
                law.force(c, c.delta, a_H, {E_star, G_star, m_star}, spring, dt);
              const double nx = c.n.x, ny = c.n.y, nz = c.n.z, l = c.l_i;
              const double Fn = f.normal;
              const Vec3d  Ft = f.tangential;
              C.sx[k] = spring.x, C.sy[k] = spring.y, C.sz[k] = spring.z;
              C.touching[k] = 1;
              C.fx[k]       = -Fn * nx + Ft.x;
              C.fy[k]       = -Fn * ny + Ft.y;
              C.fz[k]       = -Fn * nz + Ft.z;
              C.tx[k]       = l * (ny * Ft.z - nz * Ft.y); // l_i n x F_t
              C.ty[k]       = l * (nz * Ft.x - nx * Ft.z);
              C.tz[k]       = l * (nx * Ft.y - ny * Ft.x);
              C.fn[k]       = Fn;
              C.kn[k]       = f.k_n;
              C.ft_axial[k] = Ft.z;
            }
        });
      }
  }

  void DemSystem::add_wall_forces(const std::size_t begin, const std::size_t end)
  {
    ParticleStore &Pp = particles_;
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &C = wall_[w];
        // (the list is in particle order)
        const auto k0 = std::size_t(std::lower_bound(C.p.begin(), C.p.end(), std::uint32_t(begin)) - C.p.begin());
        const auto k1 = std::size_t(std::lower_bound(C.p.begin(), C.p.end(), std::uint32_t(end)) - C.p.begin());
        for (std::size_t k = k0; k < k1; ++k)
          {
            const std::uint32_t p = C.p[k];
            Pp.fx[p] += C.fx[k], Pp.fy[p] += C.fy[k], Pp.fz[p] += C.fz[k];
            Pp.tx[p] += C.tx[k], Pp.ty[p] += C.ty[k], Pp.tz[p] += C.tz[k];
          }
      }
  }

  void DemSystem::sum_wall_reactions()
  {
    // serially, in a fixed order (independent of the thread count)
    reactions_ = WallReactions{};
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &c = wall_[w];
        // (the contacts apart hold zeros: adding them leaves every sum's
        // bits as they are, so the loop adds all without a branch)
        double   F = 0.0, k_sum = 0.0, friction = 0.0;
        unsigned touching = 0;
        for (std::size_t k = 0; k < c.size(); ++k)
          {
            F += c.fn[k], k_sum += c.kn[k], friction += c.ft_axial[k];
            touching += c.kn[k] > 0.0 ? 1u : 0u;
          }
        reactions_.normal_force[w] = F, reactions_.stiffness[w] = k_sum, reactions_.contacts[w] = touching;
        if (w == die_wall)
          reactions_.die_axial_friction = friction;
      }
  }
} // namespace hotpress::dem
