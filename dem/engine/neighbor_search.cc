// Neighbour search of DemSystem: a cell grid with a skin (Verlet list).
//
// Polydisperse trick: each pair is found from its larger particle only
// (ties broken by index), which scans the cells within 2 r_i + skin of its
// centre. Small particles, the many, scan few cells; the few large ones scan
// more. Pairs are stored sorted by (i, j), i < j, so history moves from the
// old list to the new one by a merge.

#include "dem/engine/dem_system.h"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <stdexcept>

namespace hotpress::dem
{
  namespace
  {
    inline std::uint64_t pair_key(const std::uint32_t a, const std::uint32_t b)
    {
      return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
    }

    /// The keys of the listed pairs that @p keep selects, sorted (the list's order).
    template <class Keep>
    std::vector<std::uint64_t> listed_keys(const PairContacts &P, const Keep &keep)
    {
      std::vector<std::uint64_t> keys;
      for (std::size_t k = 0; k < P.size(); ++k)
        if (keep(k))
          keys.push_back(pair_key(P.i[k], P.j[k]));
      return keys;
    }

    /// @p keys with the sorted, duplicate-free @p more merged in (sorted, each once).
    void merge_keys(std::vector<std::uint64_t> &keys, const std::vector<std::uint64_t> &more)
    {
      std::vector<std::uint64_t> all;
      all.reserve(keys.size() + more.size());
      std::set_union(keys.begin(), keys.end(), more.begin(), more.end(), std::back_inserter(all));
      keys.swap(all);
    }

    /// The cell grid of a search: cells of edge h, each particle's cell
    /// coordinates, the particles of each cell (CSR).
    struct CellGrid
    {
      int                        nx = 1, ny = 1, nz = 1;
      double                     h = 0.0, skin = 0.0;
      double                     x0 = 0.0, y0 = 0.0, z0 = 0.0; ///< the grid's lower corner [m]
      std::vector<int>           cx, cy, cz;
      std::vector<std::uint32_t> start, items;
    };

    /// The pairs owned by the particles [a0, a1) (each pair by its larger
    /// particle, ties by the lower index) with d < r_a + r_b + skin, as
    /// sorted keys. Candidates are written without a branch and kept by
    /// advancing the count: the ownership and distance tests are
    /// unpredictable, and as branches they were most of the search's time.
    std::vector<std::uint64_t> scan_pairs(const ParticleStore &P, const CellGrid &g, const std::size_t a0,
                                          const std::size_t a1)
    {
      const double *__restrict X = P.x.data(), *__restrict Y = P.y.data(), *__restrict Z = P.z.data(),
                               *__restrict Rr = P.r.data();
      const std::uint32_t *__restrict It = g.items.data(), *__restrict St = g.start.data();
      const int *__restrict Cx = g.cx.data(), *__restrict Cy = g.cy.data(), *__restrict Cz = g.cz.data();
      const int    Nx = g.nx, Ny = g.ny, Nz = g.nz;
      const double H = g.h, Skin = g.skin;
      std::vector<std::uint64_t> keys(std::max<std::size_t>(16 * (a1 - a0), 1024));
      std::size_t                count = 0;
      for (std::size_t a = a0; a < a1; ++a)
        {
          const double ra = Rr[a], xa = X[a], ya = Y[a], za = Z[a];
          // the cells the ball of radius 2 r_a + skin about a reaches (the
          // largest cut-off of a pair a owns), not a cube of whole cells
          // about a's cell: 8 instead of 27 cells for a particle whose reach
          // is below the cell edge, the same pairs
          const double reach = 2.0 * ra + Skin;
          const auto   lo = [&](const double x, const double x0, const int c) {
            return std::max(0, std::min(c, int(std::floor((x - reach - x0) / H))));
          };
          const auto hi = [&](const double x, const double x0, const int c, const int N) {
            return std::max(c, std::min(N - 1, int(std::floor((x + reach - x0) / H))));
          };
          const int z0 = lo(za, g.z0, Cz[a]), z1 = hi(za, g.z0, Cz[a], Nz);
          const int y0 = lo(ya, g.y0, Cy[a]), y1 = hi(ya, g.y0, Cy[a], Ny);
          const int x0 = lo(xa, g.x0, Cx[a]), x1 = hi(xa, g.x0, Cx[a], Nx);
          for (int kz = z0; kz <= z1; ++kz)
            for (int ky = y0; ky <= y1; ++ky)
              for (int kx = x0; kx <= x1; ++kx)
                {
                  const std::size_t   c  = (std::size_t(kz) * Ny + ky) * Nx + kx;
                  const std::uint32_t e0 = St[c], e1 = St[c + 1];
                  if (count + (e1 - e0) > keys.size())
                    keys.resize(2 * keys.size() + (e1 - e0));
                  std::uint64_t *__restrict K = keys.data();
                  for (std::uint32_t e = e0; e < e1; ++e)
                    {
                      const std::uint32_t b     = It[e];
                      const double        rb    = Rr[b];
                      const bool          owned = (rb < ra) | ((rb == ra) & (b > a));
                      const double        dx = X[b] - xa, dy = Y[b] - ya, dz = Z[b] - za;
                      const double        cut = ra + rb + Skin;
                      K[count] = pair_key(std::uint32_t(a), b);
                      count += owned & (dx * dx + dy * dy + dz * dz < cut * cut);
                    }
                }
        }
      keys.resize(count);
      std::sort(keys.begin(), keys.end());
      return keys;
    }

    /// scan_pairs on several threads, each a share of the particles, the
    /// sorted shares merged: the same keys in the same order. (In a function
    /// of its own: with the parallel region in find_pairs, the serial scan
    /// ran 2 % slower on process I.)
    std::vector<std::uint64_t> scan_pairs_parallel(const ParticleStore &P, const CellGrid &g, const int threads)
    {
      const std::size_t                       n = P.size(), T = static_cast<std::size_t>(threads);
      std::vector<std::vector<std::uint64_t>> part(T);
#pragma omp parallel for schedule(static, 1) num_threads(threads)
      for (int t = 0; t < threads; ++t)
        part[std::size_t(t)] = scan_pairs(P, g, n * std::size_t(t) / T, n * std::size_t(t + 1) / T);
      std::vector<std::uint64_t> keys;
      for (const auto &k : part)
        {
          const std::size_t mid = keys.size();
          keys.insert(keys.end(), k.begin(), k.end());
          std::inplace_merge(keys.begin(), keys.begin() + std::ptrdiff_t(mid), keys.end());
        }
      return keys;
    }

    /// Cell-grid search: all pairs with d < r_a + r_b + skin, sorted keys
    /// (with several threads each scans a share of the particles).
    std::vector<std::uint64_t> find_pairs(const ParticleStore &P, const double skin, const int threads)
    {
      const std::size_t n = P.size();
      double xmin = INFINITY, ymin = INFINITY, zmin = INFINITY;
      double xmax = -INFINITY, ymax = -INFINITY, zmax = -INFINITY, rmean = 0.0;
      for (std::size_t p = 0; p < n; ++p)
        {
          if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p]) || !std::isfinite(P.z[p]))
            throw std::runtime_error("neighbour search: particle " + std::to_string(P.id[p]) +
                                     " has a non-finite position (the run became unstable; "
                                     "reduce the time-step safety factor)");
          xmin = std::min(xmin, P.x[p]), xmax = std::max(xmax, P.x[p]);
          ymin = std::min(ymin, P.y[p]), ymax = std::max(ymax, P.y[p]);
          zmin = std::min(zmin, P.z[p]), zmax = std::max(zmax, P.z[p]);
          rmean += P.r[p];
        }
      rmean /= static_cast<double>(n);
      double h = 2.0 * rmean + skin;
      // keep the grid bounded even if particles fly apart
      const double extent = std::max({xmax - xmin, ymax - ymin, zmax - zmin});
      const double max_cells_per_dim = 256.0;
      h = std::max(h, extent / max_cells_per_dim);
      const int nx = std::max(1, int((xmax - xmin) / h) + 1);
      const int ny = std::max(1, int((ymax - ymin) / h) + 1);
      const int nz = std::max(1, int((zmax - zmin) / h) + 1);
      const std::size_t n_cells = std::size_t(nx) * ny * nz;

      CellGrid g;
      g.nx = nx, g.ny = ny, g.nz = nz, g.h = h, g.skin = skin;
      g.x0 = xmin, g.y0 = ymin, g.z0 = zmin;
      std::vector<int>            cell_of(n);
      std::vector<std::uint32_t> &start = g.start, &items = g.items;
      start.assign(n_cells + 1, 0), items.resize(n);
      auto cell_index = [&](int kx, int ky, int kz) { return (std::size_t(kz) * ny + ky) * nx + kx; };
      std::vector<int> &cx = g.cx, &cy = g.cy, &cz = g.cz;
      cx.resize(n), cy.resize(n), cz.resize(n);
      for (std::size_t p = 0; p < n; ++p)
        {
          cx[p] = std::min(nx - 1, int((P.x[p] - xmin) / h));
          cy[p] = std::min(ny - 1, int((P.y[p] - ymin) / h));
          cz[p] = std::min(nz - 1, int((P.z[p] - zmin) / h));
          cell_of[p] = int(cell_index(cx[p], cy[p], cz[p]));
          ++start[cell_of[p] + 1];
        }
      for (std::size_t c = 0; c < n_cells; ++c)
        start[c + 1] += start[c];
      {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t p = 0; p < n; ++p)
          items[fill[cell_of[p]]++] = std::uint32_t(p);
      }
      return threads > 1 ? scan_pairs_parallel(P, g, threads) : scan_pairs(P, g, 0, n);
    }
  } // namespace

  void DemSystem::rebuild_neighbours()
  {
    const ParticleStore &Pp   = particles_;
    const std::size_t    n    = Pp.size();
    const double         skin = parameters_.integration.skin;

    // --- particle pairs, history carried over by merging the sorted lists ---
    std::vector<std::uint64_t> keys = find_pairs(Pp, skin, threads_);
    // A bond is an interaction, not a proximity: it stays listed however far
    // its law lets its particles flow apart, until the law breaks it. (Dropped
    // by the search beyond the skin, it would break when a rebuild happens to
    // come, and the results would depend on the skin and on the rebuilds.)
    merge_keys(keys, listed_keys(pairs_, [&](const std::size_t k) { return pairs_.flags[k] & PairContacts::bonded; }));
    install_pairs(keys);

    // --- wall candidates: particles within the skin of each wall ---
    for (unsigned w = 0; w < n_walls; ++w)
      {
        std::vector<std::uint32_t> near;
        if (walls_.present[w])
          for (std::size_t p = 0; p < n; ++p)
            {
              // the gap is minus the overlap of the wall contact
              const double gap = -wall_partner(w, walls_, Pp.x[p], Pp.y[p], Pp.z[p], Pp.wall_radius(p)).delta;
              if (gap < skin)
                near.push_back(std::uint32_t(p));
            }
        install_wall_candidates(w, near);
      }

    x_ref_      = Pp.x;
    y_ref_      = Pp.y;
    z_ref_      = Pp.z;
    scale_ref_  = radius_scale_;
    growth_dr_  = 0.0;
    walls_ref_  = walls_;
    max_disp2_  = 0.0;
    must_rebuild_ = false;
    ++counters_.rebuilds;
    ++list_generation_;
  }

  void DemSystem::extend_neighbours(const std::vector<std::uint32_t> &fast, const WallMap &A, const double dr)
  {
    // The lists' invariant (docs/model.md section 6.6): a pair not listed is
    // at least r_i + r_j + skin apart in the reference frame (the positions
    // x_ref, the walls at the build), a particle not listed for a wall at
    // least skin from it there, with the radii of the build. Each fast
    // particle gets the reference position the walls' map carries to where
    // it is now (its motion relative to the walls is nil again), and every
    // pair and wall it is now nearer than that, with the radii's change
    // since the build dr on both sides, is listed: the invariant holds
    // again, the other particles' references are untouched.
    const ParticleStore &Pp   = particles_;
    const std::size_t    n    = Pp.size();
    const double         skin = parameters_.integration.skin;
    for (const std::uint32_t f : fast)
      {
        x_ref_[f] = Pp.x[f] / A.l_r, y_ref_[f] = Pp.y[f] / A.l_r;
        z_ref_[f] = A.z_b0 + (Pp.z[f] - A.z_b) / A.l_z;
      }
    std::vector<std::uint64_t> added;
    for (const std::uint32_t f : fast)
      for (std::size_t q = 0; q < n; ++q)
        {
          const double dx = x_ref_[q] - x_ref_[f], dy = y_ref_[q] - y_ref_[f], dz = z_ref_[q] - z_ref_[f];
          const double cut = Pp.r[f] + Pp.r[q] + 2.0 * dr + skin;
          if (q != f && dx * dx + dy * dy + dz * dz < cut * cut)
            added.push_back(pair_key(f, std::uint32_t(q)));
        }
    std::sort(added.begin(), added.end());
    added.erase(std::unique(added.begin(), added.end()), added.end()); // (a pair of two fast particles: twice)
    std::vector<std::uint64_t> keys = listed_keys(pairs_, [](std::size_t) { return true; });
    const std::size_t          listed = keys.size();
    merge_keys(keys, added);
    if (keys.size() != listed)
      install_pairs(keys);
    for (unsigned w = 0; w < n_walls; ++w)
      {
        if (!walls_.present[w])
          continue;
        std::vector<std::uint32_t> near = wall_[w].p;
        for (const std::uint32_t f : fast)
          {
            const double gap =
              -wall_partner(w, walls_ref_, x_ref_[f], y_ref_[f], z_ref_[f], Pp.wall_radius(f) + dr).delta;
            if (gap < skin && !std::binary_search(wall_[w].p.begin(), wall_[w].p.end(), f))
              near.insert(std::upper_bound(near.begin(), near.end(), f), f);
          }
        if (near.size() != wall_[w].size())
          install_wall_candidates(w, near);
      }
    ++counters_.list_extensions;
    ++list_generation_;
  }

  void DemSystem::install_pairs(const std::vector<std::uint64_t> &keys)
  {
    const ParticleStore &Pp = particles_;
    const std::size_t    n  = Pp.size();
    // the sintering state exists once diffusion has been active (also when the
    // run starts hot: set_temperature() then met an empty pair list)
    const bool sintering_state = !pairs_.maxwell.empty() || diffusion_active_;
    PairContacts old = std::move(pairs_);
    PairContacts &P  = pairs_;
    P = PairContacts{};
    const std::size_t m = keys.size();
    P.i.resize(m), P.j.resize(m), P.sqrt_R0.resize(m), P.m_star.resize(m);
    P.sx.assign(m, 0.0), P.sy.assign(m, 0.0), P.sz.assign(m, 0.0), P.flags.assign(m, 0);
    if (sintering_state)
      P.maxwell.assign(m);
    for (auto *v : {&P.fx, &P.fy, &P.fz, &P.cx, &P.cy, &P.cz, &P.li, &P.lj, &P.fn})
      v->assign(m, 0.0);
    std::size_t o = 0;
    for (std::size_t k = 0; k < m; ++k)
      {
        const auto i = std::uint32_t(keys[k] >> 32), j = std::uint32_t(keys[k] & 0xffffffffu);
        P.i[k] = i, P.j[k] = j;
        // R* of the reference radii with their growth (docs/model.md section 4.8)
        P.sqrt_R0[k] = Pp.sqrt_reference_reduced_radius(i, j);
        P.m_star[k]  = Pp.pair_effective_mass(i, j);
        // advance through old pairs that disappeared (apart beyond the skin, no bond)
        while (o < old.size() && pair_key(old.i[o], old.j[o]) < keys[k])
          ++o;
        if (o < old.size() && pair_key(old.i[o], old.j[o]) == keys[k])
          {
            P.sx[k] = old.sx[o], P.sy[k] = old.sy[o], P.sz[k] = old.sz[o];
            P.flags[k] = old.flags[o];
            if (sintering_state && !old.maxwell.empty())
              P.maxwell.set(k, old.maxwell.get(o));
            P.fx[k] = old.fx[o], P.fy[k] = old.fy[o], P.fz[k] = old.fz[o], P.fn[k] = old.fn[o];
            ++o;
          }
      }

    // --- incidence (CSR): each particle's contacts in increasing pair order ---
    incidence_start_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k)
      ++incidence_start_[P.i[k] + 1], ++incidence_start_[P.j[k] + 1];
    for (std::size_t p = 0; p < n; ++p)
      incidence_start_[p + 1] += incidence_start_[p];
    incidence_.resize(2 * m);
    {
      std::vector<std::uint32_t> fill(incidence_start_.begin(), incidence_start_.end() - 1);
      for (std::size_t k = 0; k < m; ++k)
        {
          incidence_[fill[P.i[k]]++] = std::uint32_t(2 * k);
          incidence_[fill[P.j[k]]++] = std::uint32_t(2 * k + 1);
        }
    }
  }

  void DemSystem::install_wall_candidates(const unsigned w, const std::vector<std::uint32_t> &near)
  {
    WallContacts  old_w = std::move(wall_[w]);
    WallContacts &C     = wall_[w];
    C                   = WallContacts{};
    C.p                 = near;
    const std::size_t mw = C.size();
    C.sx.assign(mw, 0.0), C.sy.assign(mw, 0.0), C.sz.assign(mw, 0.0);
    C.touching.assign(mw, 0);
    for (auto *v : {&C.fx, &C.fy, &C.fz, &C.tx, &C.ty, &C.tz, &C.fn, &C.kn, &C.ft_axial})
      v->assign(mw, 0.0);
    std::size_t q = 0;
    for (std::size_t k = 0; k < mw; ++k)
      {
        while (q < old_w.size() && old_w.p[q] < C.p[k])
          ++q;
        if (q < old_w.size() && old_w.p[q] == C.p[k])
          {
            C.sx[k] = old_w.sx[q], C.sy[k] = old_w.sy[q], C.sz[k] = old_w.sz[q];
            C.touching[k] = old_w.touching[q];
            C.fn[k] = old_w.fn[q], C.kn[k] = old_w.kn[q];
          }
      }
  }
} // namespace hotpress::dem
