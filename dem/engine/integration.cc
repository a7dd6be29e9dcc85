// DemSystem: the particle side of a step. The contacts' forces are added to
// the particles in contact order (one thread as it goes; several threads
// each over its range of the list, after the sides that cross into later
// ranges, so that every sum takes its terms in the one thread's order and
// the bits agree), then the explicit central-difference (leap-frog form of
// velocity Verlet) update of velocities, spins and positions (docs/model.md §6).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  namespace
  {
    /// Contact forces added to the particles in contact order: the list is
    /// sorted by (i, j), i < j, so consecutive contacts mostly share their
    /// particle i, whose sums stay in registers until i changes (no chain of
    /// stores and reloads through memory). The j sides at or beyond @p j_end
    /// are left out (a thread's range: another thread adds them first).
    template <bool Split = false>
    struct ForceRun
    {
      explicit ForceRun(ParticleStore &p, const std::uint32_t j_end = ~std::uint32_t(0))
        : FX(p.fx.data()), FY(p.fy.data()), FZ(p.fz.data()), TX(p.tx.data()), TY(p.ty.data()), TZ(p.tz.data()),
          j_end(j_end)
      {
      }
      /// Contact (i, j): force f on i and -f on j, torques l_i c and l_j c.
      void add(const std::uint32_t i, const std::uint32_t j, const double fx, const double fy, const double fz,
               const double cx, const double cy, const double cz, const double li, const double lj)
      {
        add(i, j, fx, fy, fz);
        Tx += li * cx, Ty += li * cy, Tz += li * cz;
        if (!Split || j < j_end)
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
        if (!Split || j < j_end)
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
      std::uint32_t j_end;
      std::uint32_t p  = none;
      double        Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
    };

    /// The j sides alone, as ForceRun adds them (the contacts crossing into
    /// a later range).
    struct CrossSides
    {
      explicit CrossSides(ParticleStore &p)
        : FX(p.fx.data()), FY(p.fy.data()), FZ(p.fz.data()), TX(p.tx.data()), TY(p.ty.data()), TZ(p.tz.data())
      {
      }
      void add(std::uint32_t, const std::uint32_t j, const double fx, const double fy, const double fz,
               const double cx, const double cy, const double cz, double, const double lj)
      {
        FX[j] -= fx, FY[j] -= fy, FZ[j] -= fz;
        TX[j] += lj * cx, TY[j] += lj * cy, TZ[j] += lj * cz;
      }
      void add(std::uint32_t, const std::uint32_t j, const double fx, const double fy, const double fz)
      {
        FX[j] -= fx, FY[j] -= fy, FZ[j] -= fz;
      }
      void flush() {}

    private:
      double *__restrict FX, *__restrict FY, *__restrict FZ, *__restrict TX, *__restrict TY, *__restrict TZ;
    };

    /// The per-contact buffers of contact k into @p run (callers go in
    /// contact order). (The contacts apart hold zeros; once the activation has
    /// ended the bonds' kernel leaves a bond's torque products at zero,
    /// pair_kernel.cc: without @p bond_torques they are not added, which
    /// leaves every sum's bits as they are.)
    template <class Run>
    void add_stored_force(Run &run, const PairContacts &P, const std::size_t k, const bool bond_torques)
    {
      if (bond_torques || !(P.flags[k] & PairContacts::bonded))
        run.add(P.i[k], P.j[k], P.fx[k], P.fy[k], P.fz[k], P.cx[k], P.cy[k], P.cz[k], P.li[k], P.lj[k]);
      else
        run.add(P.i[k], P.j[k], P.fx[k], P.fy[k], P.fz[k]);
    }
  } // namespace

  void DemSystem::take_touching_results(const std::uint32_t *touching, const std::size_t n,
                                        const std::size_t offset, const bool scatter, const std::size_t r)
  {
    ParticleStore &Pp = particles_;
    PairContacts  &P  = pairs_;
    const auto    &R  = kernel_results_;
    const double *fx = R[0].data() + offset, *fy = R[1].data() + offset, *fz = R[2].data() + offset,
                 *cx = R[3].data() + offset, *cy = R[4].data() + offset, *cz = R[5].data() + offset,
                 *li = R[6].data() + offset, *lj = R[7].data() + offset, *fn = R[8].data() + offset,
                 *sx = R[9].data() + offset, *sy = R[10].data() + offset, *sz = R[11].data() + offset;
    if (!scatter) // (the forces stay in the results: integrate() adds them)
      {
        // and the places of the contacts that cross into a later range
        // (range r's; offset is its first contact, split_contacts)
        const std::uint32_t j_end = split_particle_[r + 1];
        std::uint32_t      *cross = touching_cross_.data() + offset;
        std::size_t         c     = 0;
        for (std::size_t m = 0; m < n; ++m)
          {
            const std::uint32_t k = touching[m];
            P.sx[k] = sx[m], P.sy[k] = sy[m], P.sz[k] = sz[m], P.fn[k] = fn[m];
            cross[c] = std::uint32_t(offset + m);
            c += P.j[k] >= j_end;
          }
        cross_count_[r] = c;
        return;
      }
    // contacts in increasing order (walls after, add_wall_forces)
    ForceRun<> run(Pp);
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
    ForceRun<> run(Pp);
    const bool bond_torques = activation_reached_ < 1.0;
    for (std::size_t k = 0; k < P.size(); ++k)
      add_stored_force(run, P, k, bond_torques);
    run.flush();
  }

  void DemSystem::split_contacts()
  {
    if (split_generation_ == list_generation_ && split_contact_.size() == std::size_t(threads_) + 1)
      return;
    // at particle boundaries near m r/T, so that a particle's contacts as i
    // are in one range and its range is the one its forces are summed in
    const PairContacts &P = pairs_;
    const std::size_t   T = std::size_t(std::max(threads_, 1)), m = P.size();
    const auto          n = std::uint32_t(particles_.size());
    split_contact_.assign(T + 1, m), split_particle_.assign(T + 1, n);
    split_contact_[0] = 0, split_particle_[0] = 0;
    for (std::size_t r = 1; r < T; ++r)
      {
        const std::size_t   k0 = m * r / T;
        const std::uint32_t p  = std::max(k0 < m ? P.i[k0] : n, split_particle_[r - 1]);
        split_particle_[r]     = p;
        split_contact_[r] = std::size_t(std::lower_bound(P.i.begin(), P.i.end(), p) - P.i.begin());
      }
    cross_contacts_.clear();
    for (std::size_t r = 0; r + 1 < T; ++r)
      for (std::size_t k = split_contact_[r]; k < split_contact_[r + 1]; ++k)
        if (P.j[k] >= split_particle_[r + 1])
          cross_contacts_.push_back(std::uint32_t(k));
    touching_cross_.resize(T > 1 ? m : 0); // (filled by the cold kernel with several threads)
    cross_count_.assign(T, 0);
    split_generation_ = list_generation_;
  }

  void DemSystem::add_range_forces(const ForceSource source, const std::size_t r, const bool cross)
  {
    ParticleStore      &Pp    = particles_;
    const PairContacts &P     = pairs_;
    const std::size_t   begin = split_contact_[r], end = split_contact_[r + 1];
    // (the bonds' torques as scatter_pair_forces takes them with the kernel;
    // without it the general loop gives every contact its products)
    const bool bond_torques = !kernel_pass_ || activation_reached_ < 1.0;
    const auto &R           = kernel_results_;
    // the touching contact at place m of the range's compacted results
    const auto add_touching = [&](auto &run, const std::size_t m) {
      const std::uint32_t k = kernel_touching_[m];
      run.add(P.i[k], P.j[k], R[0][m], R[1][m], R[2][m], R[3][m], R[4][m], R[5][m], R[6][m], R[7][m]);
    };
    if (cross) // (the crossing contacts of the range, in contact order)
      {
        CrossSides run(Pp);
        if (source == ForceSource::contacts)
          {
            const auto first = std::lower_bound(cross_contacts_.begin(), cross_contacts_.end(), std::uint32_t(begin));
            for (auto c = first; c != cross_contacts_.end() && *c < end; ++c)
              add_stored_force(run, P, *c, bond_torques);
          }
        else
          for (std::size_t c = 0; c < cross_count_[r]; ++c)
            add_touching(run, touching_cross_[begin + c]);
        return;
      }
    ForceRun<true> run(Pp, split_particle_[r + 1]);
    if (source == ForceSource::contacts)
      for (std::size_t k = begin; k < end; ++k)
        add_stored_force(run, P, k, bond_torques);
    else
      for (std::size_t m = begin; m < begin + touching_count_[r]; ++m)
        add_touching(run, m);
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

  void DemSystem::zero_particle_sums(const int t, const int T)
  {
    ParticleStore    &Pp = particles_;
    const std::size_t R  = split_contact_.size() - 1;
    for (std::size_t r = std::size_t(t); r < R; r += std::size_t(T))
      for (auto *v : {&Pp.fx, &Pp.fy, &Pp.fz, &Pp.tx, &Pp.ty, &Pp.tz})
        std::fill(v->begin() + split_particle_[r], v->begin() + split_particle_[r + 1], 0.0);
  }

  void DemSystem::integrate(const double dt, const ForceSource source, const bool zeroed)
  {
    const double tau_b = parameters_.integration.background_damping_time;
    const double decay = tau_b > 0.0 ? std::exp(-dt / tau_b) : 1.0; // background damping
    ParticleStore &Pp = particles_;
    displacement2_.resize(Pp.size());
    const auto move = [&](const std::size_t begin, const std::size_t end) {
      return leapfrog(Pp, x_ref_.data(), y_ref_.data(), z_ref_.data(), displacement2_.data(), begin, end, dt,
                      gravity_, decay);
    };
    const auto larger = [](const double a, const double b) { return a < b ? b : a; };
    if (source == ForceSource::summed)
      {
        // the largest displacement since the neighbour build, each thread's own, then the largest
        max_disp2_ = reduce_thread_shares(threads_, Pp.size(), 0.0, move, larger);
        return;
      }
    // Several threads, one region. A particle's terms come from the ranges
    // up to its own: the j sides that cross into later ranges first (one
    // thread, the ranges in order), then each range's own contacts, then
    // the walls; a particle's update needs its own forces only.
    const std::size_t   R = split_contact_.size() - 1;
    std::vector<double> part(R, 0.0);
    for_each_thread(threads_, [&](const int t, const int T) {
      if (!zeroed) // (else the contact kernel's region did, zero_particle_sums)
        {
          zero_particle_sums(t, T);
#pragma omp barrier
        }
      if (t == 0)
        for (std::size_t r = 0; r + 1 < R; ++r)
          add_range_forces(source, r, true);
#pragma omp barrier
      for (std::size_t r = std::size_t(t); r < R; r += std::size_t(T))
        {
          add_range_forces(source, r, false);
          add_wall_forces(split_particle_[r], split_particle_[r + 1]);
          part[r] = move(split_particle_[r], split_particle_[r + 1]);
        }
    });
    max_disp2_ = 0.0;
    for (const double v : part)
      max_disp2_ = larger(max_disp2_, v);
  }
} // namespace hotpress::dem
