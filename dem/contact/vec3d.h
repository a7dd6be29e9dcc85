#pragma once
// The small 3-vector of the contact laws (forces, velocities, springs), and
// the one rotation of a history vector into a contact's tangent plane.

#include <cmath>

namespace hotpress::dem
{
  struct Vec3d
  {
    double x = 0, y = 0, z = 0;
  };

  /// A tangential history vector (spring elongation or tangential force)
  /// rotated into the plane normal to the unit vector @p n, keeping its
  /// length: the contact frame turns with the pair, the history turns with
  /// it. The zero vector, and a vector along n, give the zero vector.
  inline Vec3d rotate_into_tangent_plane(const Vec3d &s, const Vec3d &n)
  {
    const double s_n     = s.x * n.x + s.y * n.y + s.z * n.z;
    const double len2    = s.x * s.x + s.y * s.y + s.z * s.z;
    const Vec3d  p       = {s.x - s_n * n.x, s.y - s_n * n.y, s.z - s_n * n.z};
    const double plen2   = p.x * p.x + p.y * p.y + p.z * p.z;
    const double rescale = plen2 > 0.0 ? std::sqrt(len2 / plen2) : 0.0;
    return {p.x * rescale, p.y * rescale, p.z * rescale};
  }
} // namespace hotpress::dem
