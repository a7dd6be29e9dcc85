// DemSystem: the contact kernel, the contacts' forces on vector registers:
// in the cold state every contact (apart_lanes, touching_lanes below), in
// the sintering state the bonds.
//
// In the sintering state most contacts of a step are bonds, and every bond
// takes the same arithmetic: the kinematics of the pair, the Maxwell update
// (flowing or frozen, selected per contact; docs/model.md section 4), the
// force. bond_lanes runs it over all contacts of the list, eight at a time
// on AVX-512 (the particle state gathered by index, the contact state in
// arrays: PairContacts, MaxwellStore), writes the results of the bonds that
// hold and marks them; while the smooth activation lasts, fading_lanes adds
// the bonds' fading friction spring (section 4.10). The rest (the contacts
// that are not bonds, a bond breaking now) is left to the general loop
// (pair_forces.cc), which starts again from the committed state. The laws
// are the inline functions the general loop calls (maxwell_sintering.h,
// coulomb_friction.h, fast_math.h), written without branches for this.
//
// In the cold state (no bonds) about half of the listed pairs touch: full
// lanes over the whole list lost to the general loop's early exit for the
// pairs apart (69 against 64 ns a particle-step). apart_lanes therefore
// computes only the overlap of every pair, settles the pairs apart and
// compacts the touching ones (on AVX-512, each particle's centre and radius
// one 32-byte load from a packed copy, PackedCentre, and the touching
// indices compressed in registers); touching_lanes runs the Kelvin-Voigt law on
// those, and take_touching_results (integration.cc) copies the results to
// the contacts, with one thread adding the forces to the particles in
// contact order (docs/model.md section 6.6).
//
// Compiled without FMA contraction (dem/CMakeLists.txt): the vector body
// and the scalar remainder of a loop then round every operation alike, so
// a contact gets the same bits whichever lane or thread computes it, and
// the results stay independent of the thread count. The forces go to
// per-contact buffers (the cold kernel's to its compacted results), added
// to the particles in contact order (integration.cc). GCC 12 vectorises these loops only as written: the
// masks all of the width of the doubles (flags widened to 64 bits, the
// capped flag a double), no conditional loads, the law inlined, the
// pointers copied into registers; dem/CMakeLists.txt writes its report to
// pair_kernel.vec.txt in the build directory, where each loop must appear
// as "loop vectorized".

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <cmath>
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#include <immintrin.h>
#define HOTPRESS_PACKED_LANES 1
#endif


namespace hotpress::dem
{
  namespace
  {
    /// What the kernel reads and writes: the particle state, the pair list's
    /// constants, history and result buffers.
    struct KernelArrays
    {
      const double        *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *r;
      const std::uint32_t *i, *j;
      const double        *sqrt_R0, *m_star;
      std::uint8_t        *flags, *done;
      double              *delta_v, *delta_e, *neck, *delta_max, *neck_law, *capped;
      double              *spring_force; ///< F_M of each bond, for fading_lanes (scratch)
      double *fx, *fy, *fz, *cx, *cy, *cz, *li, *lj, *fn, *sx, *sy, *sz;
    };
    /// The arrays of the particle store and the pair list the kernel works on.
    KernelArrays kernel_arrays(ParticleStore &Pp, PairContacts &P, std::uint8_t *done, double *spring_force)
    {
      MaxwellStore &M = P.maxwell;
      return {Pp.x.data(), Pp.y.data(), Pp.z.data(), Pp.vx.data(), Pp.vy.data(), Pp.vz.data(), Pp.wx.data(),
              Pp.wy.data(), Pp.wz.data(), Pp.r.data(), P.i.data(), P.j.data(), P.sqrt_R0.data(), P.m_star.data(),
              P.flags.data(), done, M.delta_v.data(), M.delta_e.data(), M.neck.data(), M.delta_max.data(),
              M.neck_law.data(), M.capped.data(), spring_force, P.fx.data(), P.fy.data(), P.fz.data(),
              P.cx.data(), P.cy.data(), P.cz.data(), P.li.data(), P.lj.data(), P.fn.data(), P.sx.data(),
              P.sy.data(), P.sz.data()};
    }

    struct KernelConstants
    {
      double                  dt, E_star, G_star, sqrt_s, s, D_eff, w_act;
      const KelvinVoigt      *kv;
      const MaxwellSintering *maxwell;
    };

    /// The kinematics of pair k (contact_kinematics.h): n from i to j, the
    /// overlap, the lever arms on the radical plane, the relative velocity at
    /// the contact point v_r = v_i - v_j + (l_i w_i + l_j w_j) x n, split
    /// into d(delta)/dt = v_r . n and v_t. Without Tangential, only
    /// d(delta)/dt = (v_i - v_j) . n (the spin term is normal to n; leaving
    /// it out saves the gathers of the spins).
    struct Lane
    {
      double d, nx, ny, nz, delta, li, lj, vn;
      Vec3d  vt;
    };
    /// The centres and radii of a pair's two particles.
    struct Ends
    {
      double xi, yi, zi, ri, xj, yj, zj, rj;
    };
    template <bool Tangential>
    HOTPRESS_LANE Lane lane_kinematics(const KernelArrays &A, const std::uint32_t i, const std::uint32_t j,
                                       const Ends &e)
    {
      Lane         c;
      const double dx = e.xj - e.xi, dy = e.yj - e.yi, dz = e.zj - e.zi;
      const double r_sum = e.ri + e.rj;
      c.d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double inv_d = 1.0 / c.d;
      c.nx = dx * inv_d, c.ny = dy * inv_d, c.nz = dz * inv_d;
      c.delta = r_sum - c.d;
      c.li    = 0.5 * (c.d + (e.ri - e.rj) * r_sum * inv_d), c.lj = c.d - c.li;
      double vrx = A.vx[i] - A.vx[j], vry = A.vy[i] - A.vy[j], vrz = A.vz[i] - A.vz[j];
      if constexpr (Tangential)
        {
          const double ax = c.li * A.wx[i] + c.lj * A.wx[j], ay = c.li * A.wy[i] + c.lj * A.wy[j],
                       az = c.li * A.wz[i] + c.lj * A.wz[j];
          vrx += ay * c.nz - az * c.ny, vry += az * c.nx - ax * c.nz, vrz += ax * c.ny - ay * c.nx;
        }
      c.vn = vrx * c.nx + vry * c.ny + vrz * c.nz;
      c.vt = {vrx - c.vn * c.nx, vry - c.vn * c.ny, vrz - c.vn * c.nz};
      return c;
    }
    /// The same, the centres gathered from the particle store.
    template <bool Tangential>
    HOTPRESS_LANE Lane lane_kinematics(const KernelArrays &A, const std::uint32_t i, const std::uint32_t j)
    {
      return lane_kinematics<Tangential>(A, i, j, {A.x[i], A.y[i], A.z[i], A.r[i], A.x[j], A.y[j], A.z[j], A.r[j]});
    }

    /// The force buffers of contact k: on i -F_n n + F_t; torque arms l_i n x F_t
    /// on i, l_j n x F_t on j.
    HOTPRESS_LANE void store_force(const KernelArrays &A, const std::size_t k, const Lane &c,
                                   const double Fn, const double Ftx, const double Fty, const double Ftz)
    {
      A.fn[k] = Fn;
      A.fx[k] = -Fn * c.nx + Ftx, A.fy[k] = -Fn * c.ny + Fty, A.fz[k] = -Fn * c.nz + Ftz;
      A.cx[k] = c.ny * Ftz - c.nz * Fty, A.cy[k] = c.nz * Ftx - c.nx * Ftz, A.cz[k] = c.nx * Fty - c.ny * Ftx;
      A.li[k] = c.li, A.lj[k] = c.lj;
    }

#ifdef HOTPRESS_PACKED_LANES
    /// x, y, z, r of eight particles on vector lanes (or vx, vy, vz, 0 of
    /// their packed velocities).
    struct Centres8
    {
      __m512d x, y, z, r;
    };
    /// The centres of particles idx[0..8): eight 32-byte loads and a 8 x 4
    /// transpose (moves only: no rounding).
    HOTPRESS_LANE Centres8 centres8(const PackedCentre *__restrict c, const std::uint32_t *__restrict idx)
    {
      const auto load = [&](const int l) { return _mm256_load_pd(&c[idx[l]].x); };
      const auto pair = [&](const int lo, const int hi) {
        return _mm512_insertf64x4(_mm512_castpd256_pd512(load(lo)), load(hi), 1);
      };
      // P0 = [c0 | c2], P1 = [c1 | c3], P2 = [c4 | c6], P3 = [c5 | c7]
      const __m512d p0 = pair(0, 2), p1 = pair(1, 3), p2 = pair(4, 6), p3 = pair(5, 7);
      // (x0 x1)(z0 z1)(x2 x3)(z2 z3), (x4 x5)(z4 z5)(x6 x7)(z6 z7); y and r alike
      const __m512d t0 = _mm512_unpacklo_pd(p0, p1), t1 = _mm512_unpackhi_pd(p0, p1);
      const __m512d t2 = _mm512_unpacklo_pd(p2, p3), t3 = _mm512_unpackhi_pd(p2, p3);
      return {_mm512_shuffle_f64x2(t0, t2, 0x88), _mm512_shuffle_f64x2(t1, t3, 0x88),
              _mm512_shuffle_f64x2(t0, t2, 0xDD), _mm512_shuffle_f64x2(t1, t3, 0xDD)};
    }
    /// Eight pairs' separation j - i, centre distance d and radii sum, with
    /// lane_kinematics' operations in its order (the same bits).
    struct Separation8
    {
      __m512d dx, dy, dz, d, r_sum;
    };
    HOTPRESS_LANE Separation8 separation8(const Centres8 &i, const Centres8 &j)
    {
      Separation8 s;
      s.dx = _mm512_sub_pd(j.x, i.x), s.dy = _mm512_sub_pd(j.y, i.y), s.dz = _mm512_sub_pd(j.z, i.z);
      s.d  = _mm512_sqrt_pd(_mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(s.dx, s.dx), _mm512_mul_pd(s.dy, s.dy)),
                                          _mm512_mul_pd(s.dz, s.dz)));
      s.r_sum = _mm512_add_pd(i.r, j.r);
      return s;
    }
#endif

    /// A block of the bonds' kernel: its contacts' geometry, by place in the
    /// block (bond_geometry), for the law's pass (bond_lanes).
    constexpr std::size_t bond_block = 256;
    struct BondGeometry
    {
      double delta[bond_block], vn[bond_block], nx[bond_block], ny[bond_block], nz[bond_block];
      double r_small[bond_block], li[bond_block], lj[bond_block];
    };

    /// The kinematics of the contacts [begin, end), at most bond_block, into
    /// @p g. (A pass of its own: with the gathers of the particles' state and
    /// the Maxwell update in one loop, its values exceed the vector registers
    /// and most of the loop's time went to spilling them.)
    template <bool Fading>
    void bond_geometry(const KernelArrays &arrays, const PackedCentre *__restrict centres,
                       const PackedCentre *__restrict velocities, const std::size_t begin, const std::size_t end,
                       BondGeometry &__restrict g)
    {
      const KernelArrays A = arrays;
      std::size_t        k = begin;
#ifdef HOTPRESS_PACKED_LANES
      // Eight contacts at a time, the centres and velocities from their packed
      // records (as apart_lanes), the arithmetic lane_kinematics' operation
      // for operation (the same bits as the scalar loop below).
      if constexpr (!Fading)
        for (; k + 8 <= end; k += 8)
          {
            const std::size_t b  = k - begin;
            const Centres8    ci = centres8(centres, A.i + k), cj = centres8(centres, A.j + k);
            const Centres8    vi = centres8(velocities, A.i + k), vj = centres8(velocities, A.j + k);
            const Separation8 sep   = separation8(ci, cj);
            const __m512d     inv_d = _mm512_div_pd(_mm512_set1_pd(1.0), sep.d);
            const __m512d     nx = _mm512_mul_pd(sep.dx, inv_d), ny = _mm512_mul_pd(sep.dy, inv_d);
            const __m512d     nz = _mm512_mul_pd(sep.dz, inv_d);
            const __m512d vrx = _mm512_sub_pd(vi.x, vj.x), vry = _mm512_sub_pd(vi.y, vj.y), vrz = _mm512_sub_pd(vi.z, vj.z);
            const __m512d vn  = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vrx, nx), _mm512_mul_pd(vry, ny)),
                                              _mm512_mul_pd(vrz, nz));
            _mm512_storeu_pd(g.delta + b, _mm512_sub_pd(sep.r_sum, sep.d)), _mm512_storeu_pd(g.vn + b, vn);
            _mm512_storeu_pd(g.nx + b, nx), _mm512_storeu_pd(g.ny + b, ny), _mm512_storeu_pd(g.nz + b, nz);
            _mm512_storeu_pd(g.r_small + b, _mm512_min_pd(cj.r, ci.r)); // std::min(r_i, r_j): r_j < r_i ? r_j : r_i
          }
#else
      (void)centres, (void)velocities;
#endif
#pragma GCC ivdep
      for (; k < end; ++k)
        {
          const std::uint32_t i = A.i[k], j = A.j[k];
          const Lane          c = lane_kinematics<false>(A, i, j);
          const std::size_t   b = k - begin;
          g.delta[b] = c.delta, g.vn[b] = c.vn, g.nx[b] = c.nx, g.ny[b] = c.ny, g.nz[b] = c.nz;
          g.r_small[b] = std::min(A.r[i], A.r[j]);
          if constexpr (Fading)
            g.li[b] = c.li, g.lj[b] = c.lj;
        }
    }

    /// The bonds of [begin, end) (maxwell_sintering.h), flowing or frozen,
    /// their geometry from bond_geometry in @p g; each bond that holds is
    /// done, one that breaks now is left to the general loop. Fading (the
    /// smooth activation has not ended): the bond's friction spring is left
    /// to fading_lanes, which this loop hands the spring force F_M.
    template <bool Flowing, bool Fading>
    void bond_law(const KernelArrays &arrays, const KernelConstants &C, const std::size_t begin,
                  const std::size_t end, const BondGeometry &__restrict g)
    {
      // a copy of the pointers in registers: the byte stores (flags) could
      // otherwise alias them, and the loop would reload them at every contact
      const KernelArrays A = arrays;
      const double dt = C.dt, E_star = C.E_star, sqrt_s = C.sqrt_s, s = C.s, D_eff = C.D_eff;
      const MaxwellSintering &law = *C.maxwell;
#pragma GCC ivdep
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::size_t   b      = k - begin;
          const std::int64_t  flags  = A.flags[k]; // (widened: masks of the width of the doubles)
          const bool          bonded = (flags & PairContacts::bonded) != 0;
          const double        delta  = g.delta[b];
          const double sqrt_R = A.sqrt_R0[k] * sqrt_s, m_star = A.m_star[k];
          const double rbar   = 2.0 * sqrt_R * sqrt_R;
          double dv = A.delta_v[k], de = A.delta_e[k], nk = A.neck[k], dm = A.delta_max[k];
          double nl = A.neck_law[k], cap = A.capped[k];
          const MaxwellSintering::Result res =
            law.step_fields(dv, de, nk, dm, nl, cap, delta, g.vn[b], dt, E_star, sqrt_R, rbar,
                            law.neck_cap(rbar, g.r_small[b]), m_star, D_eff, Flowing, s, C.w_act);
          // (a bond pulled apart beyond the separation limit, or breaking by
          // tension, goes to the general loop)
          const bool done = bonded & !law.breaks(nk, cap, res, Flowing, s) & !law.pulled_apart(delta, s);
          A.done[k]       = done; // (every lane: the general loop takes the rest)
          if (done)
            {
              A.flags[k] = static_cast<std::uint8_t>((delta > 0.0 ? PairContacts::touching : 0) |
                                                     PairContacts::bonded);
              A.delta_v[k] = dv, A.delta_e[k] = de, A.neck[k] = nk, A.delta_max[k] = dm;
              A.neck_law[k] = nl, A.capped[k] = cap;
              if constexpr (Fading)
                {
                  A.spring_force[k] = res.spring_force;
                  Lane c;
                  c.nx = g.nx[b], c.ny = g.ny[b], c.nz = g.nz[b], c.li = g.li[b], c.lj = g.lj[b];
                  store_force(A, k, c, res.normal_force, 0.0, 0.0, 0.0);
                }
              else
                {
                  // the normal force alone (its vector: bond_forces)
                  A.fn[k] = res.normal_force;
                }
            }
        }
    }

    /// The force vectors -F_n n of the bonds bond_law completed in [begin,
    /// end) without their fading spring (a bond's friction spring and its
    /// torque arms' products c = n x F_t hold zeros then, compute_pair_kernel,
    /// which need not be written again). (A pass of its own: n kept through
    /// the Maxwell update was three more values for the registers.)
    void bond_forces(const KernelArrays &arrays, const std::size_t begin, const std::size_t end,
                     const BondGeometry &__restrict g)
    {
      const KernelArrays A = arrays;
#pragma GCC ivdep
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::size_t b  = k - begin;
          const double      Fn = A.fn[k];
          if (A.done[k])
            A.fx[k] = -Fn * g.nx[b], A.fy[k] = -Fn * g.ny[b], A.fz[k] = -Fn * g.nz[b];
        }
    }

    /// The bonds of [begin, end), block by block: the geometry, then the law.
    template <bool Flowing, bool Fading>
    void bond_lanes(const KernelArrays &A, const KernelConstants &C, const PackedCentre *centres,
                    const PackedCentre *velocities, const std::size_t begin, const std::size_t end)
    {
      BondGeometry g;
      for (std::size_t b = begin; b < end; b += bond_block)
        {
          const std::size_t e = std::min(end, b + bond_block);
          bond_geometry<Fading>(A, centres, velocities, b, e, g);
          bond_law<Flowing, Fading>(A, C, b, e, g);
          if constexpr (!Fading)
            bond_forces(A, b, e, g);
        }
    }

    /// While the smooth activation lasts (w < 1), the friction spring of each
    /// bond bond_lanes completed (docs/model.md section 4.10): the
    /// contact's Coulomb spring (coulomb_friction.h) at the stiffness of the
    /// elastic overlap, capped by mu F_M, its force fading in as (1 - w) F_t
    /// (where the elastic overlap is <= 0, k_t = 0: no force, the spring kept
    /// as it was). A loop of its own: with the Maxwell update in the same loop
    /// GCC 12 did not vectorise it.
    void fading_lanes(const KernelArrays &arrays, const KernelConstants &C, const std::size_t begin,
                      const std::size_t end)
    {
      const KernelArrays A = arrays;
      const double dt = C.dt, fade = 1.0 - C.w_act, sqrt_s = C.sqrt_s;
      const double kt_factor = C.kv->tangential_stiffness_factor(C.E_star, C.G_star); // k_t = factor a_H
      const KelvinVoigt &kv  = *C.kv;
#pragma GCC ivdep
      for (std::size_t k = begin; k < end; ++k)
        {
          const bool   done = A.done[k] != 0;
          const Lane   c    = lane_kinematics<true>(A, A.i[k], A.j[k]);
          const double k_t  = kt_factor * (A.sqrt_R0[k] * sqrt_s) * std::sqrt(std::max(A.delta_e[k], 0.0));
          const Vec3d  old{A.sx[k], A.sy[k], A.sz[k]};
          Vec3d        spring = old;
          bool         sliding;
          const Vec3d  F  = kv.friction().template update<true>(spring, {c.nx, c.ny, c.nz}, c.vt, dt, k_t, A.m_star[k],
                                                 std::max(A.spring_force[k], 0.0), sliding);
          const bool   on = k_t > 0.0;
          if (done)
            {
              const double Ftx = on ? fade * F.x : 0.0, Fty = on ? fade * F.y : 0.0,
                           Ftz = on ? fade * F.z : 0.0;
              A.sx[k] = on ? spring.x : old.x, A.sy[k] = on ? spring.y : old.y;
              A.sz[k] = on ? spring.z : old.z;
              store_force(A, k, c, A.fn[k], Ftx, Fty, Ftz);
            }
        }
    }


    /// What the second pass of the cold state reads of its touching
    /// contacts, by their place m in the compacted list (written by the
    /// first pass, which loads them anyway: contiguous reads for the law's
    /// lanes instead of gathers).
    struct TouchingInputs
    {
      double        *xi, *yi, *zi, *ri, *xj, *yj, *zj, *rj, *sqrt_R0, *m_star, *sx, *sy, *sz;
      std::uint32_t *i, *j;
    };

    /// The cold state, first pass over the contacts [begin, end): which
    /// touch (delta = r_i + r_j - d > 0, the overlap the second pass
    /// computes with the same operations); the others lose their history
    /// and get zero force, as in the general loop (for a contact that never
    /// bonded, being apart and touching without overlap come to the same;
    /// nobody reads their force buffers: the forces are added from the
    /// compacted results of the touching ones).
    /// Returns how many touch; their indices go to touching[0, n) in
    /// increasing order, their inputs to @p in at the same places. (Not
    /// inlined: inlined into compute_cold_kernel the one-thread cold step ran
    /// 3.5 % slower, 48.0-48.4 against 46.5-46.6 ns.)
    __attribute__((noinline)) std::size_t apart_lanes(const KernelArrays &arrays, const PackedCentre *__restrict c,
                                                      const std::size_t begin, const std::size_t end,
                                                      std::uint32_t *__restrict touching, const TouchingInputs &in)
    {
      const KernelArrays   A = arrays;
      const TouchingInputs I = in;
      std::size_t          k = begin, n = 0;
#ifndef HOTPRESS_PACKED_LANES
      (void)c; // (the packed records serve the vector path)
#else
      // Eight pairs at a time, each particle's centre and radius one 32-byte
      // load (instead of four gathers, most of this pass's time), turned
      // into vectors of x, y, z, r by a transpose; the arithmetic is the
      // scalar loop's below, operation for operation (the same bits). The
      // touching lanes are compressed in registers to the inputs (room:
      // n + 8 <= k - begin + 8 <= end - begin).
      const __m512d zero = _mm512_setzero_pd();
      const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
      for (; k + 8 <= end; k += 8)
        {
          const Centres8 a = centres8(c, A.i + k), b = centres8(c, A.j + k);
          const Separation8 sep = separation8(a, b);
          const __m512d  gap = _mm512_sub_pd(sep.r_sum, sep.d);
          const __mmask8 on  = _mm512_cmp_pd_mask(gap, zero, _CMP_GT_OQ);
          const auto     keep = [&](double *to, const __m512d v) {
            _mm512_storeu_pd(to + n, _mm512_maskz_compress_pd(on, v));
          };
          keep(I.xi, a.x), keep(I.yi, a.y), keep(I.zi, a.z), keep(I.ri, a.r);
          keep(I.xj, b.x), keep(I.yj, b.y), keep(I.zj, b.z), keep(I.rj, b.r);
          keep(I.sqrt_R0, _mm512_loadu_pd(A.sqrt_R0 + k)), keep(I.m_star, _mm512_loadu_pd(A.m_star + k));
          keep(I.sx, _mm512_loadu_pd(A.sx + k)), keep(I.sy, _mm512_loadu_pd(A.sy + k));
          keep(I.sz, _mm512_loadu_pd(A.sz + k));
          const auto keep_index = [&](std::uint32_t *to, const __m256i v) {
            _mm256_storeu_si256(reinterpret_cast<__m256i *>(to + n), _mm256_maskz_compress_epi32(on, v));
          };
          keep_index(I.i, _mm256_loadu_si256(reinterpret_cast<const __m256i *>(A.i + k)));
          keep_index(I.j, _mm256_loadu_si256(reinterpret_cast<const __m256i *>(A.j + k)));
          keep_index(touching, _mm256_add_epi32(_mm256_set1_epi32(int(k)), lane));
          const __m128i bytes = _mm_maskz_set1_epi8(on, PairContacts::touching);
          _mm_storel_epi64(reinterpret_cast<__m128i *>(A.done + k), _mm_maskz_set1_epi8(on, 1));
          _mm_storel_epi64(reinterpret_cast<__m128i *>(A.flags + k), bytes);
          const __mmask8 off = static_cast<__mmask8>(~on);
          _mm512_mask_storeu_pd(A.sx + k, off, zero), _mm512_mask_storeu_pd(A.sy + k, off, zero);
          _mm512_mask_storeu_pd(A.sz + k, off, zero), _mm512_mask_storeu_pd(A.fn + k, off, zero);
          n += std::size_t(__builtin_popcount(on));
        }
#endif
      const std::size_t rest = k;
#pragma GCC ivdep
      for (; k < end; ++k)
        {
          const std::uint32_t i = A.i[k], j = A.j[k];
          const double dx = A.x[j] - A.x[i], dy = A.y[j] - A.y[i], dz = A.z[j] - A.z[i];
          const bool   on = (A.r[i] + A.r[j]) - std::sqrt(dx * dx + dy * dy + dz * dz) > 0.0;
          A.done[k]       = on;
          A.flags[k]      = on ? PairContacts::touching : 0;
        }
      // (a loop of its own: the compaction does not vectorise)
      for (k = rest; k < end; ++k)
        {
          const std::uint32_t i = A.i[k], j = A.j[k];
          touching[n] = std::uint32_t(k), I.i[n] = i, I.j[n] = j;
          I.xi[n] = A.x[i], I.yi[n] = A.y[i], I.zi[n] = A.z[i], I.ri[n] = A.r[i];
          I.xj[n] = A.x[j], I.yj[n] = A.y[j], I.zj[n] = A.z[j], I.rj[n] = A.r[j];
          I.sqrt_R0[n] = A.sqrt_R0[k], I.m_star[n] = A.m_star[k];
          I.sx[n] = A.sx[k], I.sy[n] = A.sy[k], I.sz[n] = A.sz[k];
          if (!A.done[k])
            A.sx[k] = 0.0, A.sy[k] = 0.0, A.sz[k] = 0.0, A.fn[k] = 0.0;
          n += A.done[k];
        }
      return n;
    }

    /// The results of the touching contacts of the cold kernel, by their
    /// place m in the compacted list (contiguous stores: scattered vector
    /// stores cost more than the scalar copy to the contacts after).
    struct TouchingResults
    {
      double *fx, *fy, *fz, *cx, *cy, *cz, *li, *lj, *fn, *sx, *sy, *sz;
    };

    /// The cold state, second pass: the Kelvin-Voigt law (kelvin_voigt.h:
    /// Hertz spring, damping, no tension, the Coulomb spring of
    /// coulomb_friction.h in its branch-free form) of the touching contacts
    /// touching[0, n), eight at a time, their inputs from apart_lanes'
    /// compacted copy (the velocities gathered by particle).
    void touching_lanes(const KernelArrays &arrays, const KernelConstants &C, const TouchingInputs &in,
                        const std::size_t n, const TouchingResults &results)
    {
      const KernelArrays    A  = arrays;
      const TouchingInputs  I  = in;
      const TouchingResults R  = results;
      const double          dt = C.dt, E_star = C.E_star, sqrt_s = C.sqrt_s;
      const double          kt_factor = C.kv->tangential_stiffness_factor(C.E_star, C.G_star); // k_t = factor a_H
      const KelvinVoigt    &law       = *C.kv;
#pragma GCC ivdep
      for (std::size_t m = 0; m < n; ++m)
        {
          const Lane   c = lane_kinematics<true>(A, I.i[m], I.j[m],
                                                 {I.xi[m], I.yi[m], I.zi[m], I.ri[m], I.xj[m], I.yj[m], I.zj[m], I.rj[m]});
          const double sqrt_R = I.sqrt_R0[m] * sqrt_s, m_star = I.m_star[m];
          const double a_H    = HertzNormal::contact_radius_from_sqrt(sqrt_R, c.delta);
          const double k_n    = KelvinVoigt::normal_stiffness(E_star, a_H);
          const double Fe     = HertzNormal::force_from_stiffness(k_n, c.delta);
          const double Fn     = std::max(Fe + law.damping().force(m_star, k_n, c.vn), 0.0);
          Vec3d        spring{I.sx[m], I.sy[m], I.sz[m]};
          bool         sliding;
          const Vec3d  Ft = law.friction().template update<true>(spring, {c.nx, c.ny, c.nz}, c.vt, dt,
                                                                  kt_factor * a_H, m_star, Fn, sliding);
          R.sx[m] = spring.x, R.sy[m] = spring.y, R.sz[m] = spring.z, R.fn[m] = Fn;
          R.fx[m] = -Fn * c.nx + Ft.x, R.fy[m] = -Fn * c.ny + Ft.y, R.fz[m] = -Fn * c.nz + Ft.z;
          R.cx[m] = c.ny * Ft.z - c.nz * Ft.y, R.cy[m] = c.nz * Ft.x - c.nx * Ft.z;
          R.cz[m] = c.nx * Ft.y - c.ny * Ft.x;
          R.li[m] = c.li, R.lj[m] = c.lj;
        }
    }
  } // namespace

  bool DemSystem::pair_kernel_applies(const bool sintering) const
  {
    // the cold state: every contact; the sintering state: the bonds; a
    // tangential viscosity of the bonds, or the kernel turned off: the
    // general loop alone
    return parameters_.integration.vector_kernel &&
           (!sintering || parameters_.sintering.tangential_viscosity_fraction == 0.0);
  }

  void DemSystem::pack_centres(const bool with_velocities, const int t, const int T)
  {
    // (each thread its share of the particles; the kernels' regions then
    // wait at a barrier before reading any)
    const ParticleStore &P            = particles_;
    const auto [begin, end]           = thread_share(P.size(), t, T);
    for (std::size_t p = begin; p < end; ++p)
      centres_[p] = {P.x[p], P.y[p], P.z[p], P.r[p]};
    if (with_velocities)
      for (std::size_t p = begin; p < end; ++p)
        velocities_[p] = {P.vx[p], P.vy[p], P.vz[p], 0.0};
  }

  void DemSystem::compute_cold_kernel(const double dt, const bool scatter)
  {
    const std::size_t n_pairs = pairs_.size();
    kernel_done_.resize(n_pairs);
    kernel_touching_.resize(n_pairs);
    for (auto &v : kernel_results_)
      v.resize(n_pairs);
    for (auto &v : kernel_inputs_)
      v.resize(n_pairs);
    for (auto &v : kernel_ends_)
      v.resize(n_pairs);
    const KernelArrays    A = kernel_arrays(particles_, pairs_, kernel_done_.data(), nullptr);
    const KernelConstants C{dt, E_star_pp_, G_star_pp_, sqrt_scale_, radius_scale_, D_eff_,
                            activation_reached_, &pair_law_, maxwell_.get()};
    auto &Rv = kernel_results_;
    centres_.resize(particles_.size());
    // each thread its ranges of the list (split_contacts; one thread: the
    // whole list), compacted into their part of kernel_touching_ and of the
    // results (and the walls' contacts, in the same region)
    const std::size_t ranges = split_contact_.size() - 1;
    touching_count_.resize(ranges);
    for_each_thread(threads_, [&](const int t, const int T) {
      pack_centres(false, t, T);
      compute_wall_kernel_shares(dt, t, T);
      if (!scatter)
        zero_particle_sums(t, T);
#pragma omp barrier
      for (std::size_t r = std::size_t(t); r < ranges; r += std::size_t(T))
        {
          const std::size_t begin = split_contact_[r], end = split_contact_[r + 1];
          std::uint32_t    *touching = kernel_touching_.data() + begin;
          auto              at       = [&](const std::size_t f) { return kernel_inputs_[f].data() + begin; };
          const TouchingInputs I{at(0), at(1), at(2),  at(3),  at(4),  at(5),  at(6),
                                 at(7), at(8), at(9), at(10), at(11), at(12),
                                 kernel_ends_[0].data() + begin, kernel_ends_[1].data() + begin};
          const std::size_t n = apart_lanes(A, centres_.data(), begin, end, touching, I);
          const TouchingResults R{Rv[0].data() + begin, Rv[1].data() + begin, Rv[2].data() + begin,
                                  Rv[3].data() + begin, Rv[4].data() + begin, Rv[5].data() + begin,
                                  Rv[6].data() + begin, Rv[7].data() + begin, Rv[8].data() + begin,
                                  Rv[9].data() + begin, Rv[10].data() + begin, Rv[11].data() + begin};
          touching_lanes(A, C, I, n, R);
          // back to the contacts (integration.cc)
          take_touching_results(touching, n, begin, scatter, r);
          touching_count_[r] = n;
        }
    });
  }

  void DemSystem::compute_pair_kernel(const double dt)
  {
    const std::size_t n_pairs = pairs_.size();
    kernel_done_.resize(n_pairs);
    kernel_spring_force_.resize(n_pairs);
    const KernelArrays A = kernel_arrays(particles_, pairs_, kernel_done_.data(), kernel_spring_force_.data());
    const KernelConstants C{dt, E_star_pp_, G_star_pp_, sqrt_scale_, radius_scale_, D_eff_,
                            activation_reached_, &pair_law_, maxwell_.get()};
    const bool flowing = diffusion_active_, fading = activation_reached_ < 1.0;
    // Once the smooth activation has ended a bond has no friction spring and
    // no tangential force, and the kernel leaves the zeros of its spring
    // and of c = n x F_t as they are (memory traffic: the list exceeds the
    // cache). They are zeros where the general loop bonds a contact or
    // computed a bond then, and after a neighbour rebuild (c is not carried
    // over); the fading springs of the activation interval are cleared at
    // the first step after it, and after a restore (a no-op unless the state
    // came from the interval: the same bits as the run that was saved).
    if (fading)
      bond_springs_set_ = true;
    else if (bond_springs_set_)
      {
        PairContacts &P = pairs_;
        for (std::size_t k = 0; k < n_pairs; ++k)
          if (P.flags[k] & PairContacts::bonded)
            P.sx[k] = P.sy[k] = P.sz[k] = P.cx[k] = P.cy[k] = P.cz[k] = 0.0;
        bond_springs_set_ = false;
      }
    centres_.resize(particles_.size()), velocities_.resize(particles_.size());
    const auto bonds   = flowing ? (fading ? bond_lanes<true, true> : bond_lanes<true, false>)
                                 : (fading ? bond_lanes<false, true> : bond_lanes<false, false>);
    // each thread its share of the list, the same for both loops
    // (and the walls' contacts, in the same region)
    for_each_thread(threads_, [&](const int t, const int T) {
      pack_centres(!fading, t, T); // (the fading bonds' geometry takes the scalar path)
      compute_wall_kernel_shares(dt, t, T);
      if (threads_ > 1)
        zero_particle_sums(t, T);
#pragma omp barrier
      const auto [begin, end] = thread_share(n_pairs, t, T);
      bonds(A, C, centres_.data(), velocities_.data(), begin, end);
      if (fading)
        fading_lanes(A, C, begin, end);
    });
    std::uint64_t done = 0;
    for (const std::uint8_t d : kernel_done_)
      done += d;
    counters_.kernel_bonds += done;
  }
} // namespace hotpress::dem
