#pragma once
// Geometry of three mutually overlapping spheres (docs/model.md section 4.8,
// "Mass conservation"): the volume T = |B_p ∩ B_j ∩ B_k| they share and the
// area of sphere p's surface inside both others, dT/dr_p. The lens balance of
// pairs (lens_geometry.h) subtracts T twice where three spheres meet;
// inclusion-exclusion to third order adds it back.
//
// The area: on the sphere of radius s about p, the points inside B_j form a
// spherical cap of angular radius a_j, cos a_j = (d_pj^2 + s^2 - r_j^2)/(2 d_pj s)
// (empty for cos a_j >= 1, the whole sphere for cos a_j <= -1); the caps of j
// and k, whose axes make the angle g (cos g = (d_pj^2 + d_pk^2 - d_jk^2) /
// (2 d_pj d_pk)), intersect in a region of area (Gauss-Bonnet on the region
// bounded by two small-circle arcs; unit sphere)
//
//   A = 2 (pi - psi) - 2 phi_j cos a_j - 2 phi_k cos a_k,
//   cos phi_j = (cos a_k - cos a_j cos g) / (sin a_j sin g),   (and j <-> k)
//   cos psi   = (cos g - cos a_j cos a_k) / (sin a_j sin a_k),
//
// for |a_j - a_k| < g < a_j + a_k; the smaller cap for g <= |a_j - a_k|, 0
// for g >= a_j + a_k. The volume: T = integral over s in [0, r_p] of
// s^2 A(s) ds, by 8-point Gauss-Legendre after a cosine substitution on the
// s where the caps meet, from the distance of p to the convex B_j ∩ B_k
// (nearest(), closed form) to r_p. Error against 64 points and the library's
// arccos: median 3.5e-7, at most 4.8e-4 of T over 8 034 random triples;
// against Monte Carlo and closed forms in tests/dem/contact/test_triple_overlap.cc.

#include "dem/contact/gauss_legendre.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  /// arccos x by Abramowitz and Stegun 4.4.46 (a polynomial of degree 7 in |x|
  /// times sqrt(1 - |x|)): |error| <= 2.2e-8 rad on [-1, 1] (tested), a
  /// fifth of the library's time; the inverse cosines were most of the
  /// triple overlaps' cost.
  inline double acos_approx(const double x)
  {
    const double a = std::fabs(x);
    const double p = ((((((-0.0012624911 * a + 0.0066700901) * a - 0.0170881256) * a + 0.0308918810) * a -
                        0.0501743046) * a + 0.0889789874) * a - 0.2145988016) * a + 1.5707963050;
    const double r = std::sqrt(std::max(0.0, 1.0 - a)) * p;
    return x < 0.0 ? M_PI - r : r;
  }

  /// Area of the intersection of two caps on the unit sphere, given the
  /// cosines of their angular radii (clamped to [-1, 1]; 1: empty cap, -1:
  /// the whole sphere) and of the angle between their axes [sr].
  inline double cap_intersection_area(const double cos_a, const double cos_b, const double cos_g)
  {
    const double ca = std::clamp(cos_a, -1.0, 1.0), cb = std::clamp(cos_b, -1.0, 1.0);
    const double cg = std::clamp(cos_g, -1.0, 1.0);
    if (ca >= 1.0 || cb >= 1.0)
      return 0.0;
    if (ca <= -1.0 || cb <= -1.0) // one cap is the whole sphere
      return 2.0 * M_PI * (1.0 - std::max(ca, cb));
    // the sines from the cosines (all angles in [0, pi]); the tests
    // g < a + b and g > |a - b| as cos g < cos|a - b|, cos g > cos(a + b)
    const double sa = std::sqrt(1.0 - ca * ca), sb = std::sqrt(1.0 - cb * cb);
    const double sg = std::sqrt(1.0 - cg * cg);
    if (!(cg > ca * cb - sa * sb)) // g >= a + b (cos(a + b), a + b in [0, 2 pi): below pi only is it a test)
      if (acos_approx(ca) + acos_approx(cb) <= M_PI)
        return 0.0;
    if (!(cg < ca * cb + sa * sb)) // g <= |a - b|: the smaller cap lies in the larger
      return 2.0 * M_PI * (1.0 - std::max(ca, cb));
    const double phi_a = acos_approx(std::clamp((cb - ca * cg) / (sa * sg), -1.0, 1.0));
    const double phi_b = acos_approx(std::clamp((ca - cb * cg) / (sb * sg), -1.0, 1.0));
    const double psi   = acos_approx(std::clamp((cg - ca * cb) / (sa * sb), -1.0, 1.0));
    return std::max(0.0, 2.0 * (M_PI - psi) - 2.0 * phi_a * ca - 2.0 * phi_b * cb);
  }

  /// Three spheres p, j, k by their radii and centre distances.
  struct Triple
  {
    static constexpr int points = 8; ///< Gauss-Legendre points of the volume's integral (6: at most 1.3e-3 of T)
    double r_p, r_j, r_k, d_pj, d_pk, d_jk;

    /// cos of the angle at p between the axes to j and to k.
    double cos_angle() const { return (d_pj * d_pj + d_pk * d_pk - d_jk * d_jk) / (2.0 * d_pj * d_pk); }
    /// Area (unit sphere) of the sphere of radius s about p inside B_j ∩ B_k [sr].
    double unit_area(const double s) const
    {
      const double cj = (d_pj * d_pj + s * s - r_j * r_j) / (2.0 * d_pj * s);
      const double ck = (d_pk * d_pk + s * s - r_k * r_k) / (2.0 * d_pk * s);
      return cap_intersection_area(cj, ck, cos_angle());
    }
    /// Whether the caps of j and k on sphere p meet (a_j + a_k > g), without
    /// inverse trigonometric functions: the test before area_p and volume.
    bool caps_meet() const
    {
      const double cj = (d_pj * d_pj + r_p * r_p - r_j * r_j) / (2.0 * d_pj * r_p);
      const double ck = (d_pk * d_pk + r_p * r_p - r_k * r_k) / (2.0 * d_pk * r_p);
      if (!(cj < 1.0) || !(ck < 1.0))
        return false;
      if (cj <= -1.0 || ck <= -1.0)
        return true;
      // cos(a_j + a_k) = cj ck - sj sk
      return cos_angle() > cj * ck - std::sqrt((1.0 - cj * cj) * (1.0 - ck * ck));
    }
    /// dT/dr_p: the area of sphere p's surface inside both others [m^2].
    double area_p() const { return r_p * r_p * unit_area(r_p); }
    /// The same three spheres seen from j (that view's p is j) and from k.
    Triple from_j() const { return Triple{r_j, r_p, r_k, d_pj, d_jk, d_pk}; }
    Triple from_k() const { return Triple{r_k, r_p, r_j, d_pk, d_jk, d_pj}; }
    /// T, whichever sphere's surface meets the others' lens (the same value
    /// from each that does; 0 for three spheres that share no volume) [m^3].
    double shared_volume() const
    {
      if (caps_meet())
        return volume();
      const Triple j = from_j(), k = from_k();
      return j.caps_meet() ? j.volume() : (k.caps_meet() ? k.volume() : 0.0);
    }
    /// The distance from centre p to the nearest point of B_j ∩ B_k (0 inside
    /// it), which is sphere j's point nearest p if inside B_k, sphere k's if
    /// inside B_j, else the intersection circle's (p at the origin, j on the
    /// x axis, k in the x-y plane) [m].
    double nearest() const
    {
      const double xk = (d_pj * d_pj + d_pk * d_pk - d_jk * d_jk) / (2.0 * d_pj);
      const double yk = std::sqrt(std::max(0.0, d_pk * d_pk - xk * xk));
      if (d_pj <= r_j && d_pk <= r_k)
        return 0.0;
      double best = 1e300;
      if (d_pj > r_j)
        {
          const double t = 1.0 - r_j / d_pj; // sphere j's nearest point: (t d_pj, 0, 0)
          const double x = t * d_pj;
          if ((x - xk) * (x - xk) + yk * yk <= r_k * r_k)
            best = d_pj - r_j;
        }
      if (d_pk > r_k)
        {
          const double t = 1.0 - r_k / d_pk;
          const double x = t * xk, y = t * yk;
          if ((x - d_pj) * (x - d_pj) + y * y <= r_j * r_j)
            best = std::min(best, d_pk - r_k);
        }
      if (best < 1e300)
        return best;
      // the circle where spheres j and k meet: centre c0 = j + l n, radius ac
      const double nx = (xk - d_pj) / d_jk, ny = yk / d_jk;
      const double l  = (d_jk * d_jk + r_j * r_j - r_k * r_k) / (2.0 * d_jk);
      const double ac = std::sqrt(std::max(0.0, r_j * r_j - l * l));
      const double cx = d_pj + l * nx, cy = l * ny;
      // p (the origin) relative to c0, its part in the circle's plane
      const double qx = -cx, qy = -cy, qn = qx * nx + qy * ny;
      const double px = qx - qn * nx, py = qy - qn * ny, pr = std::sqrt(px * px + py * py);
      // distance to the circle: sqrt(qn^2 + (pr - ac)^2)
      return std::sqrt(qn * qn + (pr - ac) * (pr - ac));
    }
    /// T = |B_p ∩ B_j ∩ B_k| [m^3]; 0 where sphere p's surface does not
    /// meet B_j ∩ B_k (disjoint, or that lens wholly inside B_p: not met in
    /// a packing of comparable spheres, docs/model.md section 4.8).
    double volume() const
    {
      if (!(unit_area(r_p) > 0.0))
        return 0.0;
      const double a = nearest();
      return integrate_cosine<points>(a, r_p, [&](const double x) { return x * x * unit_area(x); });
    }
  };
} // namespace hotpress::dem
