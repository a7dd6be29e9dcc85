// DemSystem: the particle side of a step. With several threads every
// particle gathers its contacts' forces in a fixed order (the same order in
// which one thread scatters them, so both paths give the same bits); then
// the explicit central-difference (leap-frog form of velocity Verlet)
// update of velocities, spins and positions (docs/model.md §6).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hotpress::dem
{
  void DemSystem::gather_forces()
  {
    ParticleStore      &Pp = particles_;
    const PairContacts &P  = pairs_;
    const std::size_t   n  = Pp.size();
    for_each_index(threads_, n, [&](const std::size_t p) {
        double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
        for (std::uint32_t e = incidence_start_[p]; e < incidence_start_[p + 1]; ++e)
          {
            const std::uint32_t code = incidence_[e];
            const std::uint32_t k    = code >> 1;
            // p is i: force f, torque l_i c; p is j: force -f, torque l_j c.
            // Selected, not branched (the side is unpredictable); x + (-1) f
            // is x - f exactly, so the sums keep their bits.
            const bool   is_j = (code & 1u) != 0;
            const double sgn  = is_j ? -1.0 : 1.0, l = is_j ? P.lj[k] : P.li[k];
            Fx += sgn * P.fx[k], Fy += sgn * P.fy[k], Fz += sgn * P.fz[k];
            Tx += l * P.cx[k], Ty += l * P.cy[k], Tz += l * P.cz[k];
          }
        for (unsigned w = 0; w < n_walls; ++w)
          {
            const std::int32_t slot = wall_slot_[n_walls * p + w];
            if (slot >= 0)
              {
                const WallContacts &C = wall_[w];
                Fx += C.fx[slot], Fy += C.fy[slot], Fz += C.fz[slot];
                Tx += C.tx[slot], Ty += C.ty[slot], Tz += C.tz[slot];
              }
          }
        Pp.fx[p] = Fx, Pp.fy[p] = Fy, Pp.fz[p] = Fz;
        Pp.tx[p] = Tx, Pp.ty[p] = Ty, Pp.tz[p] = Tz;
      });
  }

  void DemSystem::integrate(const double dt)
  {
    ParticleStore &Pp = particles_;
    const std::size_t n = Pp.size();
    const double g = gravity_;
    const double tau_b = parameters_.integration.background_damping_time;
    const double decay = tau_b > 0.0 ? std::exp(-dt / tau_b) : 1.0; // background damping
    // the largest displacement since the neighbour build, each thread's own, then the largest
    std::vector<double> part_d2(std::size_t(std::max(threads_, 1)), 0.0);
    for_thread_shares(threads_, n, [&](const std::size_t begin, const std::size_t end, const int t) {
      double max_d2 = 0.0;
      for (std::size_t p = begin; p < end; ++p)
        {
          const double im = Pp.inv_mass[p], iI = Pp.inv_inertia[p];
          // v(n+1/2) = v(n-1/2) + dt F/m;  x(n+1) = x(n) + dt v(n+1/2)
          Pp.vx[p] += dt * Pp.fx[p] * im;
          Pp.vy[p] += dt * Pp.fy[p] * im;
          Pp.vz[p] += dt * (Pp.fz[p] * im - g);
          Pp.wx[p] += dt * Pp.tx[p] * iI;
          Pp.wy[p] += dt * Pp.ty[p] * iI;
          Pp.wz[p] += dt * Pp.tz[p] * iI;
          if (decay < 1.0)
            {
              Pp.vx[p] *= decay, Pp.vy[p] *= decay, Pp.vz[p] *= decay;
              Pp.wx[p] *= decay, Pp.wy[p] *= decay, Pp.wz[p] *= decay;
            }
          Pp.x[p] += dt * Pp.vx[p];
          Pp.y[p] += dt * Pp.vy[p];
          Pp.z[p] += dt * Pp.vz[p];
          const double ddx = Pp.x[p] - x_ref_[p], ddy = Pp.y[p] - y_ref_[p], ddz = Pp.z[p] - z_ref_[p];
          max_d2 = std::max(max_d2, ddx * ddx + ddy * ddy + ddz * ddz);
        }
      part_d2[t] = max_d2;
    });
    max_disp2_ = *std::max_element(part_d2.begin(), part_d2.end());
  }
} // namespace hotpress::dem
