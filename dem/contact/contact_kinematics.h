#pragma once
// Contact kinematics: the geometry and relative motion of one contact,
// computed once per contact and step and read-only afterwards
// (ARCHITECTURE.md 2). The laws (kelvin_voigt.h, maxwell_sintering.h) take
// it as input; they never recompute it.
//
// Conventions (as in hertz_normal.h): the unit normal n points from particle
// i to partner j; the overlap delta = r_i + r_j - d_ij is positive in
// contact; the normal rate vn = d(delta)/dt is positive when the partners
// approach; v_t is the tangential velocity of i relative to j at the contact
// point. A wall is partner j with infinite radius and mass and a prescribed
// velocity (ARCHITECTURE.md 3): the same ContactKinematics, with the lever
// arm of j zero.

#include "dem/contact/vec3d.h"

#include <cmath>

namespace hotpress::dem
{
  /// Geometry and relative motion of a contact (docs/model.md §3).
  struct ContactKinematics
  {
    Vec3d  n;          ///< unit normal from i to j
    double delta = 0;  ///< overlap [m], + in contact
    double l_i = 0;    ///< lever arm of i: centre of i to the contact point [m]
    double l_j = 0;    ///< lever arm of j (0 for a wall) [m]
    double vn  = 0;    ///< d(delta)/dt [m/s], + approaching
    Vec3d  vt;         ///< tangential velocity of i relative to j at the contact point [m/s]
  };

  /// Rigid-body state of a contact partner at its centre.
  struct BodyMotion
  {
    Vec3d v; ///< velocity [m/s]
    Vec3d w; ///< angular velocity [rad/s]
  };

  /// The centre-to-centre vector of a particle pair and the sum of radii: the
  /// part of the geometry that decides whether the pair touches, before any
  /// square root.
  struct PairSeparation
  {
    double dx, dy, dz; ///< x_j - x_i [m]
    double d2;         ///< |x_j - x_i|^2 [m^2]
    double r_sum;      ///< r_i + r_j [m]
    /// Whether the spheres are apart or just touch: d >= r_i + r_j.
    bool separated() const { return d2 >= r_sum * r_sum; }
    /// delta = r_i + r_j - d [m].
    double overlap() const { return r_sum - std::sqrt(d2); }
  };

  inline PairSeparation pair_separation(const Vec3d &x_i, const double r_i, const Vec3d &x_j,
                                        const double r_j)
  {
    const double dx = x_j.x - x_i.x, dy = x_j.y - x_i.y, dz = x_j.z - x_i.z;
    return {dx, dy, dz, dx * dx + dy * dy + dz * dz, r_i + r_j};
  }

  namespace internal
  {
    /// Relative velocity at the contact point from the relative centre
    /// velocity u = v_i - v_j and the spin term a = l_i w_i + l_j w_j:
    /// v_r = u + a x n; vn = v_r . n; v_t = v_r - vn n.
    inline void set_relative_motion(ContactKinematics &c, const double ux, const double uy,
                                    const double uz, const double ax, const double ay,
                                    const double az)
    {
      const Vec3d &n   = c.n;
      const double vrx = ux + (ay * n.z - az * n.y);
      const double vry = uy + (az * n.x - ax * n.z);
      const double vrz = uz + (ax * n.y - ay * n.x);
      c.vn             = vrx * n.x + vry * n.y + vrz * n.z;
      c.vt             = {vrx - c.vn * n.x, vry - c.vn * n.y, vrz - c.vn * n.z};
    }
  } // namespace internal

  /// Kinematics of a touching particle pair (s from pair_separation, d > 0).
  /// The contact point is on the radical plane of the two spheres:
  /// l_i = (d + (r_i - r_j)(r_i + r_j)/d)/2, l_j = d - l_i.
  inline ContactKinematics pair_kinematics(const PairSeparation &s, const double r_i,
                                           const double r_j, const BodyMotion &b_i,
                                           const BodyMotion &b_j)
  {
    ContactKinematics c;
    const double      d = std::sqrt(s.d2), inv_d = 1.0 / d;
    c.n     = {s.dx * inv_d, s.dy * inv_d, s.dz * inv_d}; // from i to j
    c.delta = s.r_sum - d;                                // r_i + r_j - d
    c.l_i   = 0.5 * (d + (r_i - r_j) * s.r_sum * inv_d);
    c.l_j   = d - c.l_i;
    // v_r = v_i - v_j + (l_i w_i + l_j w_j) x n
    internal::set_relative_motion(c, b_i.v.x - b_j.v.x, b_i.v.y - b_j.v.y, b_i.v.z - b_j.v.z,
                                  c.l_i * b_i.w.x + c.l_j * b_j.w.x,
                                  c.l_i * b_i.w.y + c.l_j * b_j.w.y,
                                  c.l_i * b_i.w.z + c.l_j * b_j.w.z);
    return c;
  }

  /// A wall as contact partner j of a particle: the unit normal from the
  /// particle into the wall, the overlap, and the wall's prescribed velocity
  /// at the contact. Infinite radius and mass: R* = r_i, m* = m_i.
  struct WallPartner
  {
    Vec3d  n;        ///< unit normal from the particle into the wall
    double delta;    ///< overlap [m], + in contact (-delta is the gap)
    Vec3d  velocity; ///< velocity of the wall surface [m/s]
  };

  /// The bore of a die of radius R about the z axis, expanding at dR/dt:
  /// delta = rho + r - R, n = (x, y, 0)/rho (rho = 0: n = x-axis), wall
  /// velocity dR/dt n.
  inline WallPartner bore_partner(const double x, const double y, const double r,
                                  const double R, const double R_rate)
  {
    WallPartner  w{};
    const double rho = std::sqrt(x * x + y * y);
    w.delta          = rho + r - R;
    if (rho > 0.0)
      w.n.x = x / rho, w.n.y = y / rho;
    else
      w.n.x = 1.0;
    w.velocity.x = R_rate * w.n.x, w.velocity.y = R_rate * w.n.y;
    return w;
  }

  /// A plane face z = z_face below the particle (the lower punch), moving at
  /// v_face along z: delta = z_face - (z - r), n = -z.
  inline WallPartner face_below(const double z, const double r, const double z_face,
                                const double v_face)
  {
    WallPartner w{};
    w.delta      = z_face - (z - r);
    w.n.z        = -1.0;
    w.velocity.z = v_face;
    return w;
  }

  /// A plane face z = z_face above the particle (the upper punch), moving at
  /// v_face along z: delta = z + r - z_face, n = +z.
  inline WallPartner face_above(const double z, const double r, const double z_face,
                                const double v_face)
  {
    WallPartner w{};
    w.delta      = z + r - z_face;
    w.n.z        = 1.0;
    w.velocity.z = v_face;
    return w;
  }

  /// Kinematics of a particle of radius r touching a wall (delta > 0): the
  /// lever arm to the wall surface is l_i = r - delta, the wall does not spin,
  /// v_r = v_i - v_wall + l_i w_i x n.
  inline ContactKinematics wall_kinematics(const WallPartner &wall, const double r,
                                           const BodyMotion &b)
  {
    ContactKinematics c;
    c.n     = wall.n;
    c.delta = wall.delta;
    c.l_i   = r - wall.delta;
    c.l_j   = 0.0;
    internal::set_relative_motion(c, b.v.x - wall.velocity.x, b.v.y - wall.velocity.y,
                                  b.v.z - wall.velocity.z, c.l_i * b.w.x, c.l_i * b.w.y,
                                  c.l_i * b.w.z);
    return c;
  }
} // namespace hotpress::dem
