#pragma once
// Geometry of two overlapping spheres (docs/model.md section 4.8, "Mass
// conservation"): the lens they share and its two caps, split by the radical
// plane (the plane of the intersection circle).
//
//   sphere i (radius r_i) and sphere j (radius r_j), centre distance d;
//   radical plane at l_i = (d^2 + r_i^2 - r_j^2) / (2 d) from centre i
//   (l_j = d - l_i from centre j); cap heights h_i = r_i - l_i, h_j = r_j - l_j;
//   cap volume V_cap(r, h) = pi h^2 (3 r - h) / 3;
//   lens volume V_lens = V_cap(r_i, h_i) + V_cap(r_j, h_j);
//   intersection-circle radius a = sqrt(r_i^2 - l_i^2).
//
// The cap of sphere i is the part of sphere i beyond the radical plane
// (towards j): the union of two spheres is sphere i without its cap plus
// sphere j without its cap, so "sphere volume less its caps" is a particle's
// share of the union (exact for pairs; where three spheres overlap, caps of
// one sphere overlap each other and the share is underestimated by the
// triple-overlap volume).
//
// Degenerate cases are clamped: no overlap (d >= r_i + r_j) gives empty caps;
// a sphere inside the other (d <= |r_i - r_j|) has lost all of its volume to
// the cap (h = 2 r) and the other none.

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  /// V_cap(r, h) = pi h^2 (3 r - h) / 3 [m^3], h clamped to [0, 2 r].
  inline double cap_volume(const double r, const double h)
  {
    const double hc = std::clamp(h, 0.0, 2.0 * r);
    return (M_PI / 3.0) * hc * hc * (3.0 * r - hc); // a product: no division in the loop
  }

  /// The lens of two spheres and its caps.
  struct Lens
  {
    double l_i = 0.0, l_j = 0.0; ///< distances of the radical plane from the centres [m]
    double h_i = 0.0, h_j = 0.0; ///< cap heights (clamped to [0, 2r]) [m]
    double a   = 0.0;            ///< radius of the intersection circle [m]
    double cap_i = 0.0, cap_j = 0.0; ///< cap volumes [m^3]
    double volume() const { return cap_i + cap_j; }
    /// d(cap_i)/d(r_i) at fixed d and r_j: pi a^2 (1 - r_i/d) + pi h_i^2 [m^2]
    /// (dV_cap/dh = pi (2 r h - h^2) = pi a^2, dh_i/dr_i = 1 - r_i/d,
    /// dV_cap/dr at fixed h = pi h^2).
    double dcap_i_dri(const double r_i, const double d) const
    {
      return M_PI * a * a * (1.0 - r_i / d) + M_PI * h_i * h_i;
    }
    /// d(cap_j)/d(r_j) at fixed d and r_i [m^2].
    double dcap_j_drj(const double r_j, const double d) const
    {
      return M_PI * a * a * (1.0 - r_j / d) + M_PI * h_j * h_j;
    }
  };

  /// The lens of spheres r_i and r_j at centre distance d >= 0.
  inline Lens lens(const double r_i, const double r_j, const double d)
  {
    Lens L;
    if (!(d < r_i + r_j))
      {
        L.l_i = r_i, L.l_j = r_j;
        return L;
      }
    if (!(d > std::fabs(r_i - r_j)))
      {
        // one sphere inside the other: the smaller one is all cap
        const bool i_small = r_i < r_j || (r_i == r_j);
        L.h_i   = i_small ? 2.0 * r_i : 0.0;
        L.h_j   = i_small ? 0.0 : 2.0 * r_j;
        L.l_i   = r_i - L.h_i;
        L.l_j   = r_j - L.h_j;
        L.cap_i = cap_volume(r_i, L.h_i);
        L.cap_j = cap_volume(r_j, L.h_j);
        return L;
      }
    L.l_i   = (d * d + r_i * r_i - r_j * r_j) / (2.0 * d);
    L.l_j   = d - L.l_i;
    L.h_i   = std::clamp(r_i - L.l_i, 0.0, 2.0 * r_i);
    L.h_j   = std::clamp(r_j - L.l_j, 0.0, 2.0 * r_j);
    L.a     = std::sqrt(std::max(0.0, r_i * r_i - L.l_i * L.l_i));
    L.cap_i = cap_volume(r_i, L.h_i);
    L.cap_j = cap_volume(r_j, L.h_j);
    return L;
  }

  /// Volume of a sphere of radius r [m^3].
  inline double sphere_volume(const double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
} // namespace hotpress::dem
