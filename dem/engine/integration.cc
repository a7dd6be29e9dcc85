// DemSystem: the particle side of a step. With several threads every
// particle gathers its contacts' forces in a fixed order (the same order in
// which one thread scatters them, so both paths give the same bits), each
// thread for the particles it then moves; then
// the explicit central-difference (leap-frog form of velocity Verlet)
// update of velocities, spins and positions (docs/model.md §6).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  namespace
  {
    /// One thread adding contact forces to the particles in contact order:
    /// the list is sorted by (i, j), i < j, so consecutive contacts mostly
    /// share their particle i, whose sums stay in registers until i changes
    /// (no chain of stores and reloads through memory); each sum takes the
    /// contributions in the same order as gather_forces, so the bits agree.
    struct ForceRun
    {
      explicit ForceRun(ParticleStore &p)
        : FX(p.fx.data()), FY(p.fy.data()), FZ(p.fz.data()), TX(p.tx.data()), TY(p.ty.data()), TZ(p.tz.data())
      {
      }
      /// Contact (i, j): force f on i and -f on j, torques l_i c and l_j c.
      void add(const std::uint32_t i, const std::uint32_t j, const double fx, const double fy, const double fz,
               const double cx, const double cy, const double cz, const double li, const double lj)
      {
        add(i, j, fx, fy, fz);
        Tx += li * cx, Ty += li * cy, Tz += li * cz;
        TX[j] += lj * cx, TY[j] += lj * cy, TZ[j] += lj * cz;
      }
      /// The same without torque (c = 0).
      void add(const std::uint32_t i, const std::uint32_t j, const double fx, const double fy, const double fz)
      {
        if (i != p)
          {
            flush();
            p = i, Fx = FX[i], Fy = FY[i], Fz = FZ[i], Tx = TX[i], Ty = TY[i], Tz = TZ[i];
          }
        Fx += fx, Fy += fy, Fz += fz;
        FX[j] -= fx, FY[j] -= fy, FZ[j] -= fz; // (j > i: never the particle in registers)
      }
      void flush()
      {
        if (p != none)
          FX[p] = Fx, FY[p] = Fy, FZ[p] = Fz, TX[p] = Tx, TY[p] = Ty, TZ[p] = Tz;
        p = none;
      }

    private:
      static constexpr std::uint32_t none = ~std::uint32_t(0);
      double *__restrict FX, *__restrict FY, *__restrict FZ, *__restrict TX, *__restrict TY, *__restrict TZ;
      std::uint32_t p  = none;
      double        Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
    };
  } // namespace

  void DemSystem::gather_forces(const std::size_t begin, const std::size_t end)
  {
    ParticleStore      &Pp = particles_;
    const PairContacts &P  = pairs_;
    for (std::size_t p = begin; p < end; ++p)
      {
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
      }
  }

  void DemSystem::take_touching_results(const std::uint32_t *touching, const std::size_t n,
                                        const std::size_t offset, const bool scatter)
  {
    ParticleStore &Pp = particles_;
    PairContacts  &P  = pairs_;
    const auto    &R  = kernel_results_;
    const double *fx = R[0].data() + offset, *fy = R[1].data() + offset, *fz = R[2].data() + offset,
                 *cx = R[3].data() + offset, *cy = R[4].data() + offset, *cz = R[5].data() + offset,
                 *li = R[6].data() + offset, *lj = R[7].data() + offset, *fn = R[8].data() + offset,
                 *sx = R[9].data() + offset, *sy = R[10].data() + offset, *sz = R[11].data() + offset;
    if (!scatter)
      {
        for (std::size_t m = 0; m < n; ++m)
          {
            const std::uint32_t k = touching[m];
            P.sx[k] = sx[m], P.sy[k] = sy[m], P.sz[k] = sz[m], P.fn[k] = fn[m];
            P.fx[k] = fx[m], P.fy[k] = fy[m], P.fz[k] = fz[m];
            P.cx[k] = cx[m], P.cy[k] = cy[m], P.cz[k] = cz[m];
            P.li[k] = li[m], P.lj[k] = lj[m];
          }
        return;
      }
    // as gather_forces sums them: contacts in increasing order, walls after;
    // the sums of the particle i a run of contacts shares in registers
    ForceRun run(Pp);
    for (std::size_t m = 0; m < n; ++m)
      {
        const std::uint32_t k = touching[m];
        P.sx[k] = sx[m], P.sy[k] = sy[m], P.sz[k] = sz[m], P.fn[k] = fn[m];
        run.add(P.i[k], P.j[k], fx[m], fy[m], fz[m], cx[m], cy[m], cz[m], li[m], lj[m]);
      }
    run.flush();
  }

  void DemSystem::scatter_pair_forces()
  {
    ParticleStore      &Pp = particles_;
    const PairContacts &P  = pairs_;
    // (the contacts apart hold zeros, as in the gather; once the activation
    // has ended the bonds' kernel leaves a bond's torque products at zero,
    // pair_kernel.cc, and adding them would leave every sum's bits as they are)
    ForceRun   run(Pp);
    const bool bond_torques = activation_reached_ < 1.0;
    for (std::size_t k = 0; k < P.size(); ++k)
      if (bond_torques || !(P.flags[k] & PairContacts::bonded))
        run.add(P.i[k], P.j[k], P.fx[k], P.fy[k], P.fz[k], P.cx[k], P.cy[k], P.cz[k], P.li[k], P.lj[k]);
      else
        run.add(P.i[k], P.j[k], P.fx[k], P.fy[k], P.fz[k]);
    run.flush();
  }

  namespace
  {
    /// The update of particles [begin, end) (integrate() below), on arrays
    /// that do not alias, so that the compiler puts it on vector lanes;
    /// returns the largest squared displacement since the neighbour build.
    /// (Each value as the scalar loop rounds it: the same expressions, the
    /// same contractions.) The squared displacements go to @p d2 and their
    /// maximum is taken after the loop, in eight running maxima: a maximum
    /// inside the loop keeps the compiler from vectorising it (without
    /// -ffinite-math-only) and chains every particle on one compare.
    double leapfrog(ParticleStore &Pp, const double *__restrict x_ref, const double *__restrict y_ref,
                    const double *__restrict z_ref, double *__restrict d2, const std::size_t begin,
                    const std::size_t end, const double dt, const double g, const double decay)
    {
      double *__restrict vx = Pp.vx.data(), *__restrict vy = Pp.vy.data(), *__restrict vz = Pp.vz.data();
      double *__restrict wx = Pp.wx.data(), *__restrict wy = Pp.wy.data(), *__restrict wz = Pp.wz.data();
      double *__restrict x = Pp.x.data(), *__restrict y = Pp.y.data(), *__restrict z = Pp.z.data();
      const double *__restrict fx = Pp.fx.data(), *__restrict fy = Pp.fy.data(), *__restrict fz = Pp.fz.data();
      const double *__restrict tx = Pp.tx.data(), *__restrict ty = Pp.ty.data(), *__restrict tz = Pp.tz.data();
      const double *__restrict inv_m = Pp.inv_mass.data(), *__restrict inv_I = Pp.inv_inertia.data();
      // (the background damping: a factor on every velocity, 1 when off)
      const bool damped = decay < 1.0;
      const double k    = damped ? decay : 1.0;
      // (distinct arrays: no dependence between iterations. GCC drops the
      // __restrict of these locals once the function is inlined, and would
      // need more run-time alias checks than it makes)
#pragma GCC ivdep
      for (std::size_t p = begin; p < end; ++p)
        {
          const double im = inv_m[p], iI = inv_I[p];
          // v(n+1/2) = v(n-1/2) + dt F/m;  x(n+1) = x(n) + dt v(n+1/2)
          double ux = vx[p] + dt * fx[p] * im, uy = vy[p] + dt * fy[p] * im, uz = vz[p] + dt * (fz[p] * im - g);
          double ox = wx[p] + dt * tx[p] * iI, oy = wy[p] + dt * ty[p] * iI, oz = wz[p] + dt * tz[p] * iI;
          if (damped)
            ux *= k, uy *= k, uz *= k, ox *= k, oy *= k, oz *= k;
          vx[p] = ux, vy[p] = uy, vz[p] = uz, wx[p] = ox, wy[p] = oy, wz[p] = oz;
          const double px = x[p] + dt * ux, py = y[p] + dt * uy, pz = z[p] + dt * uz;
          x[p] = px, y[p] = py, z[p] = pz;
          const double ddx = px - x_ref[p], ddy = py - y_ref[p], ddz = pz - z_ref[p];
          d2[p] = ddx * ddx + ddy * ddy + ddz * ddz;
        }
      // the largest (exact in any order; a NaN is passed over, as std::max did)
      double m[8] = {};
      std::size_t p = begin;
      for (; p + 8 <= end; p += 8)
        for (int l = 0; l < 8; ++l)
          m[l] = m[l] < d2[p + std::size_t(l)] ? d2[p + std::size_t(l)] : m[l];
      for (; p < end; ++p)
        m[0] = m[0] < d2[p] ? d2[p] : m[0];
      double max_d2 = 0.0;
      for (const double v : m)
        max_d2 = max_d2 < v ? v : max_d2;
      return max_d2;
    }
  } // namespace

  void DemSystem::integrate(const double dt, const bool gather)
  {
    const double tau_b = parameters_.integration.background_damping_time;
    const double decay = tau_b > 0.0 ? std::exp(-dt / tau_b) : 1.0; // background damping
    // the largest displacement since the neighbour build, each thread's own,
    // then the largest; with @p gather each thread first gathers the forces
    // of the particles it then moves (one region: a particle's update needs
    // its own forces only)
    displacement2_.resize(particles_.size());
    max_disp2_ = reduce_thread_shares(
      threads_, particles_.size(), 0.0,
      [&](const std::size_t begin, const std::size_t end) {
        if (gather)
          gather_forces(begin, end);
        return leapfrog(particles_, x_ref_.data(), y_ref_.data(), z_ref_.data(), displacement2_.data(), begin, end,
                        dt, gravity_, decay);
      },
      [](const double a, const double b) { return a < b ? b : a; });
  }
} // namespace hotpress::dem
