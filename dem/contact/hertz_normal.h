#pragma once
// Hertz normal elastic force F_e = (4/3) E* sqrt(R*) delta^{3/2} (docs/model.md §3).
//
// Conventions for every contact law in dem/: the normal n points from
// particle i to partner j; the overlap delta = r_i + r_j - d_ij is positive in
// contact; its rate delta_dot is positive when the partners approach; a
// compressive normal force is positive. A wall is partner j with infinite
// radius and mass (R* = r_i, m* = m_i).
//
// Textbook Hertz: F_e = (4/3) E* sqrt(R*) delta^{3/2}, tangent stiffness
// k_n = dF_e/d(delta) = 2 E* sqrt(R* delta) = 2 E* a_H with the Hertz contact
// radius a_H = sqrt(R* delta). The reference writes the law with
// rbar = 2 r_i r_j/(r_i + r_j) and E/(1 - nu^2); its printed prefactor then
// differs from textbook Hertz by sqrt(2). We use textbook Hertz (docs/model.md §3).

#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  /// Effective modulus of a pair: 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j.
  /// A rigid partner (E = inf) contributes nothing.
  inline double effective_modulus(const double E_i, const double nu_i, const double E_j,
                                  const double nu_j)
  {
    const double c_i = (1.0 - nu_i * nu_i) / E_i;
    const double c_j = std::isinf(E_j) ? 0.0 : (1.0 - nu_j * nu_j) / E_j;
    return 1.0 / (c_i + c_j);
  }

  /// Effective shear modulus: 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j.
  inline double effective_shear_modulus(const double G_i, const double nu_i, const double G_j,
                                        const double nu_j)
  {
    const double c_i = (2.0 - nu_i) / G_i;
    const double c_j = std::isinf(G_j) ? 0.0 : (2.0 - nu_j) / G_j;
    return 1.0 / (c_i + c_j);
  }

  /// Effective radius R* = r_i r_j/(r_i + r_j); R* = r_i for a wall (r_j = inf).
  inline double effective_radius(const double r_i, const double r_j)
  {
    return std::isinf(r_j) ? r_i : r_i * r_j / (r_i + r_j);
  }

  /// Effective mass m* = m_i m_j/(m_i + m_j); m* = m_i for a wall.
  inline double effective_mass(const double m_i, const double m_j)
  {
    return std::isinf(m_j) ? m_i : m_i * m_j / (m_i + m_j);
  }

  /// The law as pure functions of the pair's E*, R* and the overlap; the
  /// force loop calls the *_from_* forms with the contact radius it already has.
  struct HertzNormal
  {
    /// Throws std::invalid_argument unless E* and R* are positive and finite.
    static void validate(const double E_star, const double R_star)
    {
      if (!(E_star > 0.0) || !std::isfinite(E_star))
        throw std::invalid_argument("HertzNormal: effective modulus E* = " +
                                    std::to_string(E_star) + " Pa must be positive and finite");
      if (!(R_star > 0.0) || !std::isfinite(R_star))
        throw std::invalid_argument("HertzNormal: effective radius R* = " +
                                    std::to_string(R_star) + " m must be positive and finite");
    }
    /// Contact radius a_H = sqrt(R* delta) [m] (0 out of contact).
    static double contact_radius(const double R_star, const double delta)
    {
      return delta > 0.0 ? std::sqrt(R_star * delta) : 0.0;
    }
    /// a_H = sqrt(R*) sqrt(delta) for delta >= 0, from sqrt(R*) (the pair
    /// contacts keep sqrt(R*) as a constant) [m].
    static double contact_radius_from_sqrt(const double sqrt_R_star, const double delta)
    {
      return sqrt_R_star * std::sqrt(delta);
    }
    /// k_n = 2 E* a_H [N/m].
    static double stiffness_from_radius(const double E_star, const double a_H)
    {
      return 2.0 * E_star * a_H;
    }
    /// F_e = (2/3) k_n delta, which is (4/3) E* sqrt(R*) delta^{3/2} [N].
    static double force_from_stiffness(const double k_n, const double delta)
    {
      return (2.0 / 3.0) * k_n * delta;
    }
    /// F_e = (4/3) E* sqrt(R*) delta^{3/2} [N] (0 out of contact).
    static double force(const double E_star, const double R_star, const double delta)
    {
      return delta > 0.0 ? (4.0 / 3.0) * E_star * std::sqrt(R_star) * delta * std::sqrt(delta)
                         : 0.0;
    }
    /// k_n = 2 E* sqrt(R* delta) [N/m].
    static double stiffness(const double E_star, const double R_star, const double delta)
    {
      return stiffness_from_radius(E_star, contact_radius(R_star, delta));
    }
    /// Elastic energy (8/15) E* sqrt(R*) delta^{5/2} = (2/5) F_e delta [J].
    static double energy(const double E_star, const double R_star, const double delta)
    {
      return 0.4 * force(E_star, R_star, delta) * (delta > 0.0 ? delta : 0.0);
    }
    /// The overlap that carries force F >= 0 (inverse of force()).
    static double overlap_for_force(const double E_star, const double R_star, const double F)
    {
      return F > 0.0 ? std::cbrt(std::pow(0.75 * F / (E_star * std::sqrt(R_star)), 2.0)) : 0.0;
    }
  };
} // namespace hotpress::dem
