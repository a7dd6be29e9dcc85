#pragma once
// The Kelvin-Voigt contact law of compaction, heating and cooling
// (docs/model.md §3), composed of its three parts, one class each:
//
//   F_n = max(F_e + F_d, 0)                 no tension (no cohesion)
//   F_e = (4/3) E* sqrt(R*) delta^{3/2}     HertzNormal,    k_n = 2 E* a_H
//   F_d = c_n vn, c_n = 2 xi sqrt(m* k_n)   NormalDamping
//   F_t = -k_t s - c_t v_t, |F_t| <= mu F_n CoulombFriction, k_t = 8 G* a_H or ratio k_n
//
// with a_H = sqrt(R* delta) the Hertz contact radius. One law for particle
// pairs and for particle-wall contacts (the wall is partner j with infinite
// radius and mass: R* = r_i, m* = m_i, and its own E*, G*, mu); a broken
// bond's faces see it about their viscous offset (maxwell_sintering.h,
// MaxwellSintering::broken_bond_overlap). Its stiffnesses set the time step
// and its energy is the elastic energy of the measurements.
// Conventions: see hertz_normal.h and contact_kinematics.h.

#include "dem/contact/contact_kinematics.h"
#include "dem/contact/coulomb_friction.h"
#include "dem/contact/hertz_normal.h"
#include "dem/contact/normal_damping.h"

#include <algorithm>

namespace hotpress::dem
{
  /// Stiffness of the tangential spring (docs/model.md §3).
  enum class TangentialStiffness
  {
    mindlin, ///< k_t = 8 G* sqrt(R* delta)
    ratio    ///< k_t = ratio * k_n
  };

  /// The constants of one contact for the law (pair: per contact; wall: per
  /// particle), at the current temperature.
  struct KelvinVoigtConstants
  {
    double E_star; ///< effective modulus E* [Pa]
    double G_star; ///< effective shear modulus G* [Pa]
    double m_star; ///< effective (mass-scaled) mass m* [kg]
  };

  class KelvinVoigt
  {
  public:
    /// What the law returns for one contact and step.
    struct Force
    {
      double normal;     ///< F_n >= 0, compressive + [N]
      Vec3d  tangential; ///< F_t on i [N]
      double k_n;        ///< normal tangent stiffness [N/m]
      double k_t;        ///< tangential spring stiffness [N/m]
      bool   sliding;    ///< on the Coulomb cap
    };

    KelvinVoigt(const NormalDamping &damping, const CoulombFriction &friction,
                const TangentialStiffness tangential, const double tangential_ratio)
      : damping_(damping), friction_(friction),
        mindlin_(tangential == TangentialStiffness::mindlin), ratio_(tangential_ratio)
    {
      if (!(tangential_ratio > 0.0) || !std::isfinite(tangential_ratio))
        throw std::invalid_argument("KelvinVoigt: tangential stiffness ratio k_t/k_n = " +
                                    std::to_string(tangential_ratio) + " must be > 0");
    }

    /// k_n = 2 E* a_H [N/m].
    static double normal_stiffness(const double E_star, const double a_H)
    {
      return HertzNormal::stiffness_from_radius(E_star, a_H);
    }
    /// k_t = 8 G* a_H (Mindlin) or ratio k_n [N/m].
    double tangential_stiffness(const double G_star, const double a_H, const double k_n) const
    {
      return mindlin_ ? CoulombFriction::mindlin_stiffness(G_star, a_H) : ratio_ * k_n;
    }
    /// k_t / a_H: 8 G* (Mindlin) or ratio 2 E*, so that k_t = factor a_H
    /// (the form the contact kernel uses, a constant of its loop).
    double tangential_stiffness_factor(const double E_star, const double G_star) const
    {
      return mindlin_ ? 8.0 * G_star : ratio_ * 2.0 * E_star;
    }
    /// k_t of a contact known by its k_n: with a_H = k_n/(2 E*), 8 G* a_H = k_n 4 G*/E* [N/m].
    double tangential_stiffness_from_normal(const double E_star, const double G_star,
                                            const double k_n) const
    {
      return mindlin_ ? k_n * 4.0 * G_star / E_star : ratio_ * k_n;
    }

    /// One step of a touching contact: @p delta > 0 the overlap the law sees
    /// (the kinematic overlap, or a broken bond's), @p a_H its Hertz contact
    /// radius sqrt(R* delta), @p spring the tangential spring (history,
    /// updated in place).
    Force force(const ContactKinematics &c, const double delta, const double a_H,
                const KelvinVoigtConstants &k, Vec3d &spring, const double dt) const
    {
      Force f;
      f.k_n           = normal_stiffness(k.E_star, a_H);                // 2 E* a_H
      const double Fe = HertzNormal::force_from_stiffness(f.k_n, delta); // (2/3) k_n delta
      f.normal        = std::max(Fe + damping_.force(k.m_star, f.k_n, c.vn), 0.0); // no tension
      f.k_t           = tangential_stiffness(k.G_star, a_H, f.k_n);
      f.tangential = friction_.update(spring, c.n, c.vt, dt, f.k_t, k.m_star, f.normal, f.sliding);
      return f;
    }

    /// Elastic energy of the Hertz spring, (2/5) F_e delta [J].
    static double elastic_energy(const double E_star, const double R_star, const double delta)
    {
      return HertzNormal::energy(E_star, R_star, delta);
    }
    /// The same for a contact known by its k_n: a_H = k_n/(2 E*), delta = a_H^2/R* [J].
    static double elastic_energy_from_stiffness(const double E_star, const double R_star,
                                                const double k_n)
    {
      const double a_H   = k_n / (2.0 * E_star);
      const double delta = a_H * a_H / R_star;
      return elastic_energy(E_star, R_star, delta);
    }

    const NormalDamping   &damping() const { return damping_; }
    const CoulombFriction &friction() const { return friction_; }

  private:
    NormalDamping   damping_;
    CoulombFriction friction_;
    bool            mindlin_;
    double          ratio_;
  };
} // namespace hotpress::dem
