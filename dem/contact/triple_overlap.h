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
// for g >= a_j + a_k.
//
// The volume: where the three surfaces meet in two points (the generic
// case of a packing's triangles), T and all three faces' areas in closed
// form (triple_faces, Triple::faces: Gauss-Bonnet and the divergence
// theorem; median 1e-12 of T against the 64-point quadrature). Elsewhere
// T = integral over s in [0, r_p] of s^2 A(s) ds (Triple::volume), by
// 8-point Gauss-Legendre after a cosine substitution on the s where the
// caps meet, from the distance of p to the convex B_j ∩ B_k (nearest(),
// closed form) to r_p: median 4e-9, at most 9e-4 of T against 64 points.
// Tests against Monte Carlo, the quadrature and closed forms in
// tests/dem/contact/test_triple_overlap.cc.

#include "dem/contact/fast_math.h"
#include "dem/contact/gauss_legendre.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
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
      if (arccos(ca) + arccos(cb) <= M_PI)
        return 0.0;
    if (!(cg < ca * cb + sa * sb)) // g <= |a - b|: the smaller cap lies in the larger
      return 2.0 * M_PI * (1.0 - std::max(ca, cb));
    const double phi_a = arccos(std::clamp((cb - ca * cg) / (sa * sg), -1.0, 1.0));
    const double phi_b = arccos(std::clamp((ca - cb * cg) / (sb * sg), -1.0, 1.0));
    const double psi   = arccos(std::clamp((cg - ca * cb) / (sa * sb), -1.0, 1.0));
    return std::max(0.0, 2.0 * (M_PI - psi) - 2.0 * phi_a * ca - 2.0 * phi_b * cb);
  }

  /// The closed form of Triple::faces (see there) for three spheres by
  /// their radii and centre distances, without branches (the triple
  /// kernel's vector lanes, dem/engine/triple_kernel.cc): returns 1 where the
  /// three surfaces meet in two points and the centres are not nearly
  /// collinear, with T [m^3] and the faces' areas A_p, A_j, A_k [m^2] (each
  /// >= 0); 0 elsewhere (the outputs then meaningless).
  HOTPRESS_LANE double triple_faces(const double r_p, const double r_j, const double r_k, const double d_pj,
                                    const double d_pk, const double d_jk, double &T, double &A_p, double &A_j,
                                    double &A_k)
  {
    // p at the origin, j at (d_pj, 0, 0), k at (xk, yk, 0), yk > 0
    const double xk  = (d_pj * d_pj + d_pk * d_pk - d_jk * d_jk) / (2.0 * d_pj);
    const double yk2 = d_pk * d_pk - xk * xk;
    const double yk  = std::sqrt(std::max(yk2, 1e-8 * d_pk * d_pk));
    // each centre's signed distance to the radical planes (l_ji = d_ij - l_ij)
    const double l_pj = (d_pj * d_pj + r_p * r_p - r_j * r_j) / (2.0 * d_pj);
    const double l_pk = (d_pk * d_pk + r_p * r_p - r_k * r_k) / (2.0 * d_pk);
    const double l_jk = (d_jk * d_jk + r_j * r_j - r_k * r_k) / (2.0 * d_jk);
    // the radical centre Q (Q.c_j = l_pj d_pj, Q.c_k = l_pk d_pk) and w^2 = r_p^2 - |Q|^2
    const double qx = l_pj, qy = (l_pk * d_pk - qx * xk) / yk;
    const double w2 = r_p * r_p - qx * qx - qy * qy;
    // the cosines of the angles between the spheres' normals where they meet
    const double c_pj = (r_p * r_p + r_j * r_j - d_pj * d_pj) / (2.0 * r_p * r_j);
    const double c_pk = (r_p * r_p + r_k * r_k - d_pk * d_pk) / (2.0 * r_p * r_k);
    const double c_jk = (r_j * r_j + r_k * r_k - d_jk * d_jk) / (2.0 * r_j * r_k);
    const double s_pj2 = 1.0 - c_pj * c_pj, s_pk2 = 1.0 - c_pk * c_pk, s_jk2 = 1.0 - c_jk * c_jk;
    // (selects on doubles, not a chain of &&: GCC 12 vectorises masks only of
    // the width of the doubles)
    double generic = yk2 > 1e-8 * d_pk * d_pk ? 1.0 : 0.0;
    generic        = w2 > 0.0 ? generic : 0.0;
    generic        = std::min(std::min(s_pj2, s_pk2), s_jk2) > 0.0 ? generic : 0.0;
    const double tiny    = 1e-300; // (keeps the lanes that are not generic finite)
    const double w       = std::sqrt(std::max(w2, 0.0));
    const double q_pj = qy, q_pk = (qx * yk - qy * xk) / d_pk;
    const double q_jk = ((d_pj - qx) * yk + qy * (xk - d_pj)) / d_jk;
    const double rho2_pj = q_pj * q_pj + w * w, rho2_pk = q_pk * q_pk + w * w, rho2_jk = q_jk * q_jk + w * w;
    auto half_arc = [&](const double q, const double rho2) {
      return arccos(std::clamp(q / std::sqrt(std::max(rho2, tiny)), -1.0, 1.0));
    };
    const double th_pj = half_arc(q_pj, rho2_pj), th_pk = half_arc(q_pk, rho2_pk), th_jk = half_arc(q_jk, rho2_jk);
    auto tau = [&](const double c_ab, const double c_ac, const double c_bc, const double s_ab2, const double s_ac2) {
      return arccos(std::clamp((c_bc - c_ab * c_ac) / std::sqrt(std::max(s_ab2 * s_ac2, tiny)), -1.0, 1.0));
    };
    const double tau_p = tau(c_pj, c_pk, c_jk, s_pj2, s_pk2);
    const double tau_j = tau(c_pj, c_jk, c_pk, s_pj2, s_jk2);
    const double tau_k = tau(c_pk, c_jk, c_pj, s_pk2, s_jk2);
    const double a_p = 2.0 * r_p * (r_p * (M_PI - tau_p) - th_pj * l_pj - th_pk * l_pk);
    const double a_j = 2.0 * r_j * (r_j * (M_PI - tau_j) - th_pj * (d_pj - l_pj) - th_jk * l_jk);
    const double a_k = 2.0 * r_k * (r_k * (M_PI - tau_k) - th_pk * (d_pk - l_pk) - th_jk * (d_jk - l_jk));
    const double t = (r_p * a_p + r_j * a_j + r_k * a_k + d_pj * (w * q_pj - th_pj * rho2_pj) +
                      d_pk * (w * q_pk - th_pk * rho2_pk) + d_jk * (w * q_jk - th_jk * rho2_jk)) /
                     3.0;
    T = std::max(0.0, t), A_p = std::max(0.0, a_p), A_j = std::max(0.0, a_j), A_k = std::max(0.0, a_k);
    return generic;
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
    /// T and the areas of the three faces of B_p ∩ B_j ∩ B_k (each sphere's
    /// surface inside the other two: dT/dr_p, dT/dr_j, dT/dr_k).
    struct Faces
    {
      double volume, area_p, area_j, area_k;
    };
    /// T and its faces in closed form where the three spheres' surfaces meet
    /// in two points P+- (the generic case: each face a lune between P+ and
    /// P- bounded by two circle arcs); false otherwise, and for nearly
    /// collinear centres (then volume(), area_p() of each view). With Q the
    /// radical centre (in the plane of the centres, P+- = Q +- w e_z), for
    /// each pair the circle where their spheres meet, of radius rho_ij about
    /// m_ij at the signed distance l_ij from centre i, q_ij = (Q - m_ij).u_ij
    /// (u_ij towards the third centre) and the half-angle theta_ij =
    /// acos(q_ij / rho_ij) of its arc inside the third sphere, and tau_i the
    /// angle between the other two spheres' normals at P+ seen on sphere i
    /// (cos tau_i = (c_jk - c_ij c_ik) / (s_ij s_ik), c_ij = (r_i^2 + r_j^2 -
    /// d_ij^2) / (2 r_i r_j), the same at every point of the circle):
    ///   A_i = 2 r_i^2 (pi - tau_i) - 2 r_i (theta_ij l_ij + theta_ik l_ik)   (Gauss-Bonnet),
    ///   T   = (1/3) [sum_i r_i A_i + sum_pairs d_ij (w q_ij - theta_ij rho_ij^2)]
    /// (the divergence theorem about Q, the faces' vector areas by Stokes
    /// from their arcs; docs/model.md section 4.8). Against the 64-point
    /// quadrature: docs and tests/dem/contact/test_triple_overlap.cc.
    bool faces(Faces &out) const
    {
      return triple_faces(r_p, r_j, r_k, d_pj, d_pk, d_jk, out.volume, out.area_p, out.area_j, out.area_k) != 0.0;
    }
    /// T, whichever sphere's surface meets the others' lens (the same value
    /// from each that does; 0 for three spheres that share no volume) [m^3].
    double shared_volume() const
    {
      if (Faces f; faces(f))
        return f.volume;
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
