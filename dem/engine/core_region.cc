#include "dem/engine/core_region.h"

#include "dem/contact/gauss_legendre.h"
#include "dem/contact/lens_geometry.h"
#include "dem/contact/triple_overlap.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/triangles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hotpress::dem
{
  namespace
  {
    bool inside(const CoreRegion &c, const double x, const double y, const double z)
    {
      return (z >= c.z_min) & (z <= c.z_max) & (x * x + y * y <= c.radius * c.radius);
    }

    /// The radical centre of spheres p, a, b: the point of their centres'
    /// plane with the same power |x - c|^2 - r^2 to all three; inside all
    /// three where they share a volume (the point of the radical line, which
    /// meets that volume, of least power).
    void radical_centre(const ParticleStore &P, const std::uint32_t p, const std::uint32_t a,
                        const std::uint32_t b, double out[3])
    {
      const double u[3] = {P.x[a] - P.x[p], P.y[a] - P.y[p], P.z[a] - P.z[p]};
      const double w[3] = {P.x[b] - P.x[p], P.y[b] - P.y[p], P.z[b] - P.z[p]};
      // 2 u.x = |u|^2 + r_p^2 - r_a^2, 2 w.x = |w|^2 + r_p^2 - r_b^2, x = s u + t w
      const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const double uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
      const double ea = 0.5 * (uu + P.r[p] * P.r[p] - P.r[a] * P.r[a]);
      const double eb = 0.5 * (ww + P.r[p] * P.r[p] - P.r[b] * P.r[b]);
      const double det = uu * ww - uw * uw;
      const double s = (ea * ww - eb * uw) / det, t = (eb * uu - ea * uw) / det;
      out[0] = P.x[p] + s * u[0] + t * w[0];
      out[1] = P.y[p] + s * u[1] + t * w[1];
      out[2] = P.z[p] + s * u[2] + t * w[2];
    }

    /// Volume of the cap {|p - s| <= r, (p - s).e >= l} inside the core, by a
    /// product quadrature (axis: 8-point GL; slice disk: 4-point GL in the
    /// area fraction, 16 angles).
    double cap_in_core(const CoreRegion &core, const double s[3], const double r,
                       const double e[3], const double l)
    {
      const double t0 = std::max(l, -r);
      if (!(t0 < r))
        return 0.0;
      // two unit vectors normal to e
      double u[3];
      if (std::fabs(e[0]) < 0.9)
        u[0] = 0.0, u[1] = -e[2], u[2] = e[1]; // e x (1, 0, 0)
      else
        u[0] = e[2], u[1] = 0.0, u[2] = -e[0]; // e x (0, 1, 0)
      const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      for (double &c : u)
        c /= un;
      const double v[3] = {e[1] * u[2] - e[2] * u[1], e[2] * u[0] - e[0] * u[2],
                           e[0] * u[1] - e[1] * u[0]};
      constexpr int n_theta = 16;
      // the slice angles' cosines and sines, once (the same values as computed in place)
      struct Angles
      {
        std::array<double, n_theta> c{}, s{};
        Angles()
        {
          for (int k = 0; k < n_theta; ++k)
            {
              const double phi = 2.0 * M_PI * (k + 0.5) / n_theta;
              c[k] = std::cos(phi), s[k] = std::sin(phi);
            }
        }
      };
      static const Angles angles;
      const auto   &gt = gauss_legendre<8>();
      const auto   &gu = gauss_legendre<4>();
      const double  tm = 0.5 * (t0 + r), th = 0.5 * (r - t0);
      // a ring of radius rr about c reaches rr sqrt(1 - e_z^2) up and down
      // and at most rr sideways: wholly inside or outside the core by more
      // than a margin far above the rounding of its points, its 16 points
      // count 16 or 0 without being evaluated (the same counts)
      const double  z_reach = std::sqrt(std::max(0.0, 1.0 - e[2] * e[2]));
      const double  margin  = 1e-9 * (std::fabs(s[2]) + std::hypot(s[0], s[1]) + core.radius + r);
      double        sum = 0.0;
      for (int a = 0; a < 8; ++a)
        {
          const double t   = tm + th * gt.x[a];
          const double rho2 = std::max(0.0, r * r - t * t);
          const double wt  = th * gt.w[a] * M_PI * rho2; // slice volume weight
          const double ctr[3] = {s[0] + e[0] * t, s[1] + e[1] * t, s[2] + e[2] * t}; // the slice's centre
          const double rc     = std::sqrt(ctr[0] * ctr[0] + ctr[1] * ctr[1]);
          for (int b = 0; b < 4; ++b)
            {
              // area fraction q in [0, 1]: radius rho sqrt(q), uniform in area
              const double q  = 0.5 * (1.0 + gu.x[b]);
              const double wq = 0.5 * gu.w[b];
              const double rr = std::sqrt(rho2 * q);
              const double dz = rr * z_reach;
              const bool all_in = rc + rr + margin <= core.radius && ctr[2] - dz - margin >= core.z_min &&
                                  ctr[2] + dz + margin <= core.z_max;
              const bool all_out = rc - rr - margin >= core.radius || ctr[2] + dz + margin <= core.z_min ||
                                   ctr[2] - dz - margin >= core.z_max;
              if (all_in || all_out)
                {
                  sum += wt * wq / n_theta * (all_in ? n_theta : 0);
                  continue;
                }
              // the points of the ring inside the core, counted (a loop the
              // compiler vectorises), then weighted
              int hits = 0;
              for (int c = 0; c < n_theta; ++c)
                {
                  const double cu = rr * angles.c[c], cv = rr * angles.s[c];
                  const double px = s[0] + e[0] * t + u[0] * cu + v[0] * cv;
                  const double py = s[1] + e[1] * t + u[1] * cu + v[1] * cv;
                  const double pz = s[2] + e[2] * t + u[2] * cu + v[2] * cv;
                  hits += inside(core, px, py, pz) ? 1 : 0;
                }
              sum += wt * wq / n_theta * hits;
            }
        }
      return sum;
    }
  } // namespace

  double CoreRegion::volume() const
  {
    return empty() ? 0.0 : M_PI * radius * radius * (z_max - z_min);
  }

  double circle_intersection_area(const double r1, const double r2, const double d)
  {
    if (!(r1 > 0.0) || !(r2 > 0.0) || d >= r1 + r2)
      return 0.0;
    if (d <= std::fabs(r1 - r2))
      {
        const double r = std::min(r1, r2);
        return M_PI * r * r;
      }
    // A = r1^2 acos(c1) + r2^2 acos(c2) - (1/2) sqrt((-d+r1+r2)(d+r1-r2)(d-r1+r2)(d+r1+r2))
    const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
    const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
    const double k  = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
    return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(0.0, k));
  }

  double sphere_in_core(const CoreRegion &core, const double x, const double y, const double z,
                        const double r)
  {
    if (core.empty() || !(r > 0.0))
      return 0.0;
    const double za = std::max(z - r, core.z_min), zb = std::min(z + r, core.z_max);
    if (!(za < zb))
      return 0.0;
    const double d = std::hypot(x, y), R = core.radius;
    if (d - r >= R)
      return 0.0;
    // slices pi (r^2 - u^2), u = t - z: wholly inside the core's circle
    auto full = [&](const double a, const double b) {
      const double ua = a - z, ub = b - z;
      return M_PI * (r * r * (ub - ua) - (ub * ub * ub - ua * ua * ua) / 3.0);
    };
    if (d + r <= R)
      return full(za, zb);
    // pieces between the heights where the slice circle touches the core circle
    std::array<double, 6> cuts{za, zb};
    std::size_t           n_cuts = 2;
    for (const double rho : {std::fabs(R - d), R + d})
      if (rho < r)
        {
          const double u = std::sqrt(r * r - rho * rho);
          for (const double t : {z - u, z + u})
            if (t > za && t < zb)
              cuts[n_cuts++] = t;
        }
    for (std::size_t k = 1; k < n_cuts; ++k) // (insertion: at most six; the order std::sort gave)
      for (std::size_t l = k; l > 0 && cuts[l] < cuts[l - 1]; --l)
        std::swap(cuts[l], cuts[l - 1]);
    double v = 0.0;
    for (std::size_t k = 0; k + 1 < n_cuts; ++k)
      v += integrate_cosine<12>(cuts[k], cuts[k + 1], [&](const double t) {
        const double rho = std::sqrt(std::max(0.0, r * r - (t - z) * (t - z)));
        return circle_intersection_area(R, rho, d);
      });
    return v;
  }

  double lens_in_core(const CoreRegion &core, const double ci[3], const double ri,
                      const double cj[3], const double rj)
  {
    if (core.empty())
      return 0.0;
    const double dx = cj[0] - ci[0], dy = cj[1] - ci[1], dz = cj[2] - ci[2];
    const double d  = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Lens   L  = lens(ri, rj, d);
    if (!(L.volume() > 0.0))
      return 0.0;
    // one sphere inside the other: the lens is the smaller sphere
    if (L.h_i >= 2.0 * ri)
      return sphere_in_core(core, ci[0], ci[1], ci[2], ri);
    if (L.h_j >= 2.0 * rj)
      return sphere_in_core(core, cj[0], cj[1], cj[2], rj);
    const double e[3] = {dx / d, dy / d, dz / d};
    // the lens lies within sqrt(a^2 + h^2) of the centre of its circle
    const double c[3] = {ci[0] + e[0] * L.l_i, ci[1] + e[1] * L.l_i, ci[2] + e[2] * L.l_i};
    const double b    = std::sqrt(L.a * L.a + std::max(L.h_i, L.h_j) * std::max(L.h_i, L.h_j));
    const double rc   = std::hypot(c[0], c[1]);
    if (rc + b <= core.radius && c[2] - b >= core.z_min && c[2] + b <= core.z_max)
      return L.volume();
    if (rc - b >= core.radius || c[2] + b <= core.z_min || c[2] - b >= core.z_max)
      return 0.0;
    const double me[3] = {-e[0], -e[1], -e[2]};
    return cap_in_core(core, ci, ri, e, L.l_i) + cap_in_core(core, cj, rj, me, L.l_j);
  }

  CoreRegion core_region(const DemSystem &system, const double margin)
  {
    const DieWalls &w = system.walls();
    CoreRegion      c;
    if (!w.present[die_wall] || !w.present[bottom_punch] || !w.present[top_punch] ||
        !(w.radius > 0.0))
      return c;
    c.radius = w.radius - margin;
    c.z_min  = w.z_bottom + margin;
    c.z_max  = w.z_top - margin;
    if (c.empty())
      c = CoreRegion{};
    return c;
  }

  CoreSolidFraction core_solid_fraction(const DemSystem &system, const CoreRegion &core)
  {
    CoreSolidFraction out;
    out.core = core;
    if (core.empty())
      {
        out.fraction = NAN;
        return out;
      }
    const ParticleStore &P = system.particles();
    const PairContacts  &C = system.pairs();
    const double         R = core.radius;
    double               V = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
      {
        const double r = P.r[p], d = std::hypot(P.x[p], P.y[p]);
        const bool cut = !(d + r <= R && P.z[p] - r >= core.z_min && P.z[p] + r <= core.z_max) &&
                         !(d - r >= R || P.z[p] + r <= core.z_min || P.z[p] - r >= core.z_max);
        out.spheres_cut += cut ? 1 : 0;
        V += sphere_in_core(core, P.x[p], P.y[p], P.z[p], r);
      }
    // (each touching pair's centre distance, for the triple overlaps; 0 apart)
    std::vector<double> distance(C.size(), 0.0);
    for (std::size_t k = 0; k < C.size(); ++k)
      {
        const std::uint32_t i = C.i[k], j = C.j[k];
        const double ci[3] = {P.x[i], P.y[i], P.z[i]}, cj[3] = {P.x[j], P.y[j], P.z[j]};
        const double dx = cj[0] - ci[0], dy = cj[1] - ci[1], dz = cj[2] - ci[2];
        const double rs = P.r[i] + P.r[j], d2 = dx * dx + dy * dy + dz * dz;
        if (!(d2 < rs * rs))
          continue;
        distance[k] = std::sqrt(d2);
        ++out.lenses_counted;
        V -= lens_in_core(core, ci, P.r[i], cj, P.r[j]);
      }
    // third order, where the mass balance counts it (docs/model.md section
    // 8.6): each triple overlap added back once, inside the core if its
    // radical centre is
    const DemParameters &par = system.parameters();
    if (par.sintering.mass_conservation && par.sintering.triple_overlaps)
      {
        Adjacency adjacency;
        adjacency.build(P.size(), C.i, C.j, [&](const std::size_t k) { return distance[k] > 0.0; });
        adjacency.each_triangle([&](const std::uint32_t p, const std::uint32_t a, const std::uint32_t b,
                                    const std::uint32_t ka, const std::uint32_t kb, const std::uint32_t kab) {
            // (the radical centre first: most triples lie outside the core)
            double c[3];
            radical_centre(P, p, a, b, c);
            if (!inside(core, c[0], c[1], c[2]))
              return;
            const Triple t{P.r[p], P.r[a], P.r[b], distance[ka], distance[kb], distance[kab]};
            const double T = t.shared_volume();
            if (!(T > 0.0))
              return;
            ++out.triples_counted;
            V += T;
          });
      }
    out.solid_volume = V;
    out.fraction     = V / core.volume();
    return out;
  }
} // namespace hotpress::dem
