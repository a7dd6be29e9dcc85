#pragma once
// Regularized Coulomb friction (docs/model.md §3): an elastic (penalty) tangential
// spring with history, capped by mu F_n by return mapping (stick below the
// cap, slide on it). The spring regularizes the discontinuous Coulomb law:
// when the sliding direction reverses the force swings through the elastic
// branch instead of chattering between +mu F_n and -mu F_n.
//
// Spring stiffness: Mindlin's k_t = 8 G* sqrt(R* delta) = 8 G* a_H, or a fixed
// ratio k_t = ratio * k_n. Optional tangential damping c_t = 2 xi_t sqrt(m* k_t)
// (counted inside the cap, as in LAMMPS's granular package).
//
// History: the spring elongation s (a vector in the contact's tangent plane).
// Each step: rotate s into the current tangent plane keeping its length
// (the contact frame turns with the pair), add v_t dt, form
// F_t = -k_t s - c_t v_t, and if |F_t| > mu F_n scale F_t onto the cap and
// reset s = -(F_t + c_t v_t)/k_t so the spring holds exactly the capped force.
// Conventions: see hertz_normal.h; F_t acts on particle i.

#include "dem/contact/fast_math.h"
#include "dem/contact/vec3d.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  class CoulombFriction
  {
  public:
    CoulombFriction(const double mu, const double tangential_damping_ratio = 0.0)
      : mu_(mu), xi_t_(tangential_damping_ratio)
    {
      if (!(mu >= 0.0) || !std::isfinite(mu))
        throw std::invalid_argument("CoulombFriction: friction coefficient mu = " +
                                    std::to_string(mu) + " must be >= 0");
      if (!(tangential_damping_ratio >= 0.0) || !(tangential_damping_ratio <= 1.0))
        throw std::invalid_argument("CoulombFriction: tangential damping ratio = " +
                                    std::to_string(tangential_damping_ratio) +
                                    " must be in [0, 1]");
    }

    /// Mindlin stiffness k_t = 8 G* a_H [N/m].
    static double mindlin_stiffness(const double G_star, const double contact_radius)
    {
      return 8.0 * G_star * contact_radius;
    }

    /// One update. n: unit normal; vt: tangential relative velocity of i
    /// w.r.t. j at the contact point; Fn >= 0; k_t > 0. Updates the spring s
    /// in place and returns the tangential force on i. @p sliding reports
    /// whether the cap was active. Lanes = true: the return mapping is
    /// computed for every contact and selected, not branched to (the
    /// contact kernel, dem/engine/pair_kernel.cc, runs it on vector lanes);
    /// the same bits, at the cost of a square root and three divisions
    /// for the contacts that stick (9 % on the cold bench, so the scalar
    /// loop branches).
    template <bool Lanes = false>
    HOTPRESS_LANE Vec3d update(Vec3d &s, const Vec3d &n, const Vec3d &vt, const double dt,
                               const double k_t, const double m_star, const double Fn,
                               bool &sliding) const
    {
      // rotate the spring into the current tangent plane, keeping its length; s += v_t dt
      const Vec3d p = rotate_into_tangent_plane(s, n);
      s             = {p.x + vt.x * dt, p.y + vt.y * dt, p.z + vt.z * dt};

      // (no square root without tangential damping, the default: 0 either way)
      const double c_t = xi_t_ > 0.0 ? 2.0 * xi_t_ * std::sqrt(m_star * k_t) : 0.0;
      Vec3d F = {-k_t * s.x - c_t * vt.x, -k_t * s.y - c_t * vt.y, -k_t * s.z - c_t * vt.z};
      const double F2  = F.x * F.x + F.y * F.y + F.z * F.z;
      const double cap = mu_ * Fn;
      sliding          = F2 > cap * cap;
      if (Lanes || sliding)
        {
          // return mapping onto the Coulomb cone
          const double scale = F2 > 0.0 ? cap / std::sqrt(F2) : 0.0;
          const Vec3d  Fc    = {F.x * scale, F.y * scale, F.z * scale};
          const Vec3d  sc    = {-(Fc.x + c_t * vt.x) / k_t, -(Fc.y + c_t * vt.y) / k_t,
                                -(Fc.z + c_t * vt.z) / k_t};
          F.x = sliding ? Fc.x : F.x, F.y = sliding ? Fc.y : F.y, F.z = sliding ? Fc.z : F.z;
          s.x = sliding ? sc.x : s.x, s.y = sliding ? sc.y : s.y, s.z = sliding ? sc.z : s.z;
        }
      return F;
    }

    double mu() const { return mu_; }
    double tangential_damping_ratio() const { return xi_t_; }

  private:
    double mu_, xi_t_;
  };
} // namespace hotpress::dem
