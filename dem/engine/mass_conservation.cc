// DemSystem: mass conservation of sintered particles (docs/model.md section
// 4.8). The viscous overlap of a bond is material that
// diffusion moved out of the contact: the lens the two spheres share at the
// centre distance of their viscous overlap alone, d_v = r_i + r_j - delta_v
// (the elastic overlap is a deformation, not a loss). Each particle loses a
// share of each lens in proportion to its mass, w_i = m_i/(m_i + m_j), and its
// radius grows so that its sphere less its shares keeps the volume of its mass:
//
//   f_p(r) = (4/3) pi r^3 - sum_bonds w_p V_lens(r_i, r_j, d_v) - (4/3) pi (r0 s)^3 = 0.
//
// The shares sum to one, so the particles' volumes add up to the volume of
// the union of the spheres (exact for pairwise overlaps). Why the mass share
// and not the radical plane (which gives the smaller sphere the larger cap,
// about r_large/r_small times the other): with the radical-plane split a
// small particle between large ones loses most of every lens and is eaten by
// its neighbours' growth (dV_lens/dr_j = 2 pi r_j h_j enters its balance at
// full weight); its free surface vanishes, its radius runs to any bound and
// the total volume is lost (measured on process I: mean growth 19 %, solid
// volume -5 % at the end of the hold). With the mass share the coupling of a
// particle to its neighbours' growth is weighted by its own mass fraction,
// and each particle's balance is dominated by its own free surface.
//
// One Newton sweep in each step of the DEM, warm-started at the last radius,
//   r <- r - f_p / f_p',  f_p' = 4 pi r^2 - sum_bonds w_p 2 pi r_p h_p,
// with dV_lens/dr_p = 2 pi r_p h_p (the part of sphere p's surface inside the
// other sphere, beyond the radical plane), the neighbours' radii those of the
// step before (Jacobi). What one sweep leaves (the coupling to the
// neighbours' growth in the same step) is part of the next step's f_p, so it
// does not accumulate: it stays of the order of one step's lens growth and is
// in solid_volume_error (<= 1.5e-6 measured on process I while the bonds flow). Why one: the
// sweeps repeated to a 1e-14 tolerance never reached it in 55 245 of 56 556
// steps of process I (the Jacobi coupling converges slowly), cost 30 % of the
// run at 4 sweeps a step, and one sweep gives the same densities within 1e-4
// (docs/model.md section 4.8).
//
// With Sintering/triple overlaps the balance is inclusion-exclusion to third
// order: the volume T that three mutually bonded spheres share, which their
// three lenses subtract twice, is added back, shared by mass (w_p = m_p /
// (m_p + m_j + m_k)), and dT/dr_p (the area of sphere p inside both others)
// enters f_p' (dem/contact/triple_overlap.h; docs/model.md section 4.8). The
// exhaustion test keeps the lenses' free surface (an estimate from below).
//
// The growth is geometric: it adds to each bond's viscous overlap and its
// largest overlap, so it makes neither an elastic force nor a neck (the
// neck grows with the approach of the centres only), and the viscous
// distance d_v does not change. Where less than a fraction
// Sintering/minimum free surface of a particle's sphere is outside its
// neighbours (4 pi r^2 - sum of 2 pi r h over its bonds; overlapping caps
// counted twice, so an estimate from below), or its radius has grown by
// Sintering/maximum radius growth, the matter has nowhere to go: the
// particle keeps its radius and its bonds stop sintering (they are capped,
// elastic about their viscous overlap).

#include "dem/contact/lens_geometry.h"
#include "dem/contact/triple_overlap.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"
#include "dem/engine/triangles.h"
#include "dem/engine/triple_kernel.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  namespace
  {
    constexpr std::uint8_t lost_volume = PairContacts::bonded | PairContacts::broken;
  }

  // Third order (Sintering/triple overlaps): the volume T each triangle of
  // bonds shares, subtracted twice by its three lenses, is added back to its
  // particles' balances, shared by mass, and dT/dr_v to their derivatives.
  // Each triangle once (at its particle of least index), and only where one
  // of its particles takes a Newton step; gathered in the threads' shares of
  // particles into batches, T and its faces in closed form on vector lanes
  // (triple_kernel.h; the quadrature where the closed form does not hold),
  // then added in the order of the particles (the same sums for any number
  // of threads). The free surface that decided exhaustion is the lenses' (an
  // estimate from below: with the surface's second-order correction, which
  // counts a part free where three caps overlap on it, the radii ran away on
  // process I; docs/model.md section 4.8).
  void DemSystem::add_triple_overlaps()
  {
    const ParticleStore &P = particles_;
    const PairContacts  &C = pairs_;
    const std::size_t    n = P.size();
    // the triangles change only with the pair list or the set of bonds with
    // a lens: found again only then
    bool same = lens_triangles_generation_ == list_generation_ && lens_kept_.size() == C.size();
    lens_kept_.resize(C.size());
    for (std::size_t k = 0; k < C.size(); ++k)
      {
        const std::uint8_t kept = lens_volume_[k] > 0.0;
        same                    = same && lens_kept_[k] == kept;
        lens_kept_[k]           = kept;
      }
    if (!same)
      {
        lens_adjacency_.build(n, C.i, C.j, [&](const std::size_t k) { return lens_kept_[k] != 0; });
        lens_triangles_.build(lens_adjacency_);
        lens_triangles_generation_ = list_generation_;
      }
    triple_records_.resize(std::size_t(std::max(threads_, 1)));
    triple_batches_.resize(triple_records_.size());
    for_thread_shares(threads_, n, [&](const std::size_t begin, const std::size_t end, const int t) {
      TripleBatch &batch = triple_batches_[std::size_t(t)];
      batch.clear();
      for (std::size_t p = begin; p < end; ++p)
        for (std::uint32_t x = lens_triangles_.start[p]; x < lens_triangles_.start[p + 1]; ++x)
          {
            const TriangleList::Triangle &t = lens_triangles_.at[x];
            if (balance_[p].state == 2 || balance_[t.a].state == 2 || balance_[t.b].state == 2)
              batch.push(std::uint32_t(p), t.a, t.b, P.r[p], P.r[t.a], P.r[t.b], lens_distance_[t.e_pa],
                         lens_distance_[t.e_pb], lens_distance_[t.e_ab]);
          }
      compute_triple_faces(batch);
      std::vector<TripleRecord> &out = triple_records_[std::size_t(t)];
      out.clear();
      for (std::size_t e = 0; e < batch.size(); ++e)
        {
          const std::uint32_t p = batch.p[e], a = batch.a[e], b = batch.b[e];
          // (dT/dr only where it enters a Newton step)
          const bool np = balance_[p].state == 2, na = balance_[a].state == 2, nb = balance_[b].state == 2;
          if (batch.generic[e] != 0.0)
            {
              if (batch.volume[e] > 0.0)
                out.push_back(TripleRecord{p, a, b, batch.volume[e], np ? batch.area_p[e] : 0.0,
                                           na ? batch.area_a[e] : 0.0, nb ? batch.area_b[e] : 0.0});
              continue;
            }
          // no two points common to the three surfaces: the quadrature, from
          // a sphere whose surface meets the others' lens
          const Triple at_p{batch.r_p[e], batch.r_a[e], batch.r_b[e], batch.d_pa[e], batch.d_pb[e], batch.d_ab[e]};
          const Triple at_a = at_p.from_j(), at_b = at_p.from_k();
          const bool   mp = at_p.caps_meet(), ma = at_a.caps_meet(), mb = at_b.caps_meet();
          if (!mp && !ma && !mb)
            continue; // no shared volume (or a lens inside the third sphere: not met in a packing)
          out.push_back(TripleRecord{p, a, b, mp ? at_p.volume() : (ma ? at_a.volume() : at_b.volume()),
                                     mp && np ? at_p.area_p() : 0.0, ma && na ? at_a.area_p() : 0.0,
                                     mb && nb ? at_b.area_p() : 0.0});
        }
    });
    for (const auto &records : triple_records_)
      for (const TripleRecord &R : records)
        {
          const double mp = P.r0[R.p] * P.r0[R.p] * P.r0[R.p], ma = P.r0[R.a] * P.r0[R.a] * P.r0[R.a],
                       mb = P.r0[R.b] * P.r0[R.b] * P.r0[R.b], total = mp + ma + mb;
          balance_[R.p].lost -= mp / total * R.volume, balance_[R.p].dlost -= mp / total * R.area_p;
          balance_[R.a].lost -= ma / total * R.volume, balance_[R.a].dlost -= ma / total * R.area_a;
          balance_[R.b].lost -= mb / total * R.volume, balance_[R.b].dlost -= mb / total * R.area_b;
        }
  }

  // Passes as in the force loop (dem_system.cc, step()): each contact's lens
  // on its own, then each particle gathers its contacts in increasing contact
  // order (the incidence lists), so the sums, and the results, are the same
  // for any number of threads.
  void DemSystem::conserve_mass()
  {
    ParticleStore &P = particles_;
    PairContacts  &C = pairs_;
    const std::size_t n = P.size(), m = C.size();
    const double      s = radius_scale_;
    const double phi_min    = parameters_.sintering.minimum_free_surface;
    const double g_max      = parameters_.sintering.maximum_radius_growth;
    // the bound on one step's growth, for the steps this sweep stands for
    const double step_limit = parameters_.sintering.maximum_growth_per_step *
                              double(parameters_.sintering.mass_conservation_interval);
    grown_.resize(n);
    exhausted_.assign(n, 0);
    regrown_.assign(n, 0);
    lens_volume_.resize(m), lens_distance_.resize(m), lens_share_i_.resize(m), lens_area_i_.resize(m), lens_area_j_.resize(m);
    // 1. each bond's lens at the distance of its viscous overlap, the mass
    //    share of particle i, the parts of the spheres' surfaces inside the other
    for_thread_shares(threads_, m, [&](const std::size_t begin, const std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = C.i[k], j = C.j[k];
          const double        ri = P.r[i], rj = P.r[j];
          const double        dv = (C.flags[k] & lost_volume) && C.maxwell.delta_v[k] > 0.0
                                     ? ri + rj - C.maxwell.delta_v[k] * s
                                     : 0.0;
          lens_distance_[k] = dv;
          if (!(dv > 0.0))
            {
              lens_volume_[k] = lens_share_i_[k] = lens_area_i_[k] = lens_area_j_[k] = 0.0;
              continue;
            }
          const Lens   L  = lens(ri, rj, dv);
          const double mi = P.r0[i] * P.r0[i] * P.r0[i], mj = P.r0[j] * P.r0[j] * P.r0[j];
          lens_volume_[k]  = L.volume();
          lens_share_i_[k] = mi / (mi + mj);
          lens_area_i_[k]  = 2.0 * M_PI * ri * L.h_i;
          lens_area_j_[k]  = 2.0 * M_PI * rj * L.h_j;
        }
    });
    // 2. each particle's share of its lenses, its derivative and its surface
    //    inside its neighbours (exhausted where too little is outside), and
    //    one Newton step of its radius (Jacobi)
    auto balance = [&](const std::size_t p) {
      Balance B;
      double  inside = 0.0;
      for (std::uint32_t e = incidence_start_[p]; e < incidence_start_[p + 1]; ++e)
        {
          const std::uint32_t code = incidence_[e];
          const std::uint32_t k    = code >> 1;
          const double        w    = code & 1u ? 1.0 - lens_share_i_[k] : lens_share_i_[k];
          const double        A    = code & 1u ? lens_area_j_[k] : lens_area_i_[k];
          B.lost += w * lens_volume_[k], B.dlost += w * A, inside += A;
        }
      if (B.lost == 0.0 && P.growth[p] == 1.0)
        return B;
      const double r = P.r[p], sphere_area = 4.0 * M_PI * r * r;
      B.state       = !(sphere_area - inside > phi_min * sphere_area) || P.growth[p] >= g_max ? 1 : 2;
      B.sphere_area = sphere_area; // (one value for the test and the derivative: 4 pi r^2 not fused into either)
      return B;
    };
    // (returns the radius change)
    auto newton = [&](const std::size_t p, const Balance &B) {
      const double r = P.r[p], r_mass = P.r0[p] * s;
      const double f  = sphere_volume(r) - B.lost - sphere_volume(r_mass);
      const double fp = B.sphere_area - B.dlost;
      // no growth below the unsintered radius nor beyond g_max; at most
      // maximum_growth_per_step in one time step
      const double r_new = std::clamp(r - f / fp, std::max(r_mass, (1.0 - step_limit) * r),
                                      std::min(r_mass * g_max, (1.0 + step_limit) * r));
      if (r_new == r)
        return false;
      P.growth[p] = r_new / r_mass;
      P.r[p]      = r_mass * P.growth[p];
      grown_[p]   = P.r[p] - r;
      // (the growth may change where the radius rounds to the same value:
      // R* of its contacts follows the growth, as a rebuild computes it)
      regrown_[p] = 1;
      return true;
    };
    const bool triples = parameters_.sintering.triple_overlaps;
    if (triples)
      {
        balance_.resize(n);
        for_thread_shares(threads_, n, [&](const std::size_t begin, const std::size_t end, int) {
          for (std::size_t p = begin; p < end; ++p)
            balance_[p] = balance(p);
        });
        add_triple_overlaps();
      }
    // (each thread's flags and largest growth, then combined)
    struct Share
    {
      bool   any_exhausted = false, any = false;
      double max_dr        = 0.0;
    };
    const Share all = reduce_thread_shares(threads_, n, Share{}, [&](const std::size_t begin, const std::size_t end) {
      Share out;
      for (std::size_t p = begin; p < end; ++p)
        {
          const Balance B = triples ? balance_[p] : balance(p);
          grown_[p]       = 0.0;
          if (B.state == 1)
            exhausted_[p] = 1, out.any_exhausted = true;
          else if (B.state == 2 && newton(p, B))
            out.any = true, out.max_dr = std::max(out.max_dr, std::fabs(grown_[p]));
        }
      return out;
    }, [](const Share &a, const Share &b) {
      return Share{a.any_exhausted || b.any_exhausted, a.any || b.any, std::max(a.max_dr, b.max_dr)};
    });
    const bool   any_exhausted = all.any_exhausted, any = all.any;
    const double max_dr        = all.max_dr;
    if (!any && !any_exhausted)
      return;
    // 3. the growth is geometric: into the viscous and largest overlaps of the
    //    bonds (at T0), R* of every contact follows the radii
    const double inv_s = 1.0 / s;
    for_thread_shares(threads_, m, [&](const std::size_t begin, const std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = C.i[k], j = C.j[k];
          if (regrown_[i] | regrown_[j])
            {
              const double g = grown_[i] + grown_[j];
              if (C.flags[k] & lost_volume)
                {
                  C.maxwell.delta_v[k] += g * inv_s;
                  C.maxwell.delta_max[k] += g * inv_s;
                }
              C.sqrt_R0[k] = P.sqrt_reference_reduced_radius(i, j);
            }
          if (any_exhausted && (exhausted_[i] || exhausted_[j]) &&
              (C.flags[k] & PairContacts::bonded) && C.maxwell.capped[k] == 0.0)
            C.maxwell.capped[k] = 1.0; // no free surface left: sintering of this bond ends
        }
    });
    for (std::size_t p = 0; p < n; ++p)
      counters_.surfaces_exhausted += exhausted_[p];
    growth_dr_ += max_dr;
  }

  double DemSystem::solid_volume() const
  {
    const ParticleStore &P = particles_;
    const PairContacts  &C = pairs_;
    double               V = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
      V += sphere_volume(P.r[p]);
    if (C.maxwell.empty())
      return V;
    std::vector<double> dv(C.size(), 0.0);
    for (std::size_t k = 0; k < C.size(); ++k)
      if ((C.flags[k] & lost_volume) && C.maxwell.delta_v[k] > 0.0)
        {
          const double ri = P.r[C.i[k]], rj = P.r[C.j[k]];
          dv[k] = ri + rj - C.maxwell.delta_v[k] * radius_scale_;
          V -= lens(ri, rj, dv[k]).volume();
        }
    if (parameters_.sintering.triple_overlaps)
      {
        // each triple overlap of three bonds' lenses once (as conserve_mass counts it)
        Adjacency adjacency;
        adjacency.build(P.size(), C.i, C.j, [&](const std::size_t k) {
          return dv[k] > 0.0 && lens(P.r[C.i[k]], P.r[C.j[k]], dv[k]).volume() > 0.0;
        });
        adjacency.each_triangle([&](const std::uint32_t p, const std::uint32_t a, const std::uint32_t b,
                                    const std::uint32_t ka, const std::uint32_t kb, const std::uint32_t kab) {
          const Triple t{P.r[p], P.r[a], P.r[b], dv[ka], dv[kb], dv[kab]};
          V += t.shared_volume();
        });
      }
    return V;
  }

  double DemSystem::mass_volume() const
  {
    double V = 0.0;
    for (std::size_t p = 0; p < particles_.size(); ++p)
      V += sphere_volume(particles_.r0[p] * radius_scale_);
    return V;
  }
} // namespace hotpress::dem
