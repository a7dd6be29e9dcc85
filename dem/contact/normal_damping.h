#pragma once
// Viscous normal damping as a fraction of critical (docs/model.md §3):
// F_d = c_n delta_dot, c_n = 2 xi sqrt(m* k_n), with k_n the current Hertz
// tangent stiffness and m* the (mass-scaled) effective mass. Because
// k_n ~ delta^{1/2}, c_n ~ delta^{1/4}: this is Tsuji et al.'s (1992) damping,
// whose coefficient of restitution depends on xi only, not on the impact
// velocity (alpha_Tsuji = 2 sqrt(3/2) xi in their notation).
// Conventions: see hertz_normal.h.

#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  class NormalDamping
  {
  public:
    explicit NormalDamping(const double damping_ratio) : xi_(damping_ratio)
    {
      if (!(damping_ratio >= 0.0) || !(damping_ratio <= 1.0))
        throw std::invalid_argument("NormalDamping: damping ratio xi = " +
                                    std::to_string(damping_ratio) +
                                    " must be a fraction of critical in [0, 1]");
    }
    /// c_n = 2 xi sqrt(m* k_n) [N s/m].
    double coefficient(const double m_star, const double k_n) const
    {
      return 2.0 * xi_ * std::sqrt(m_star * k_n);
    }
    /// F_d = c_n delta_dot [N] (positive when approaching).
    double force(const double m_star, const double k_n, const double delta_dot) const
    {
      return coefficient(m_star, k_n) * delta_dot;
    }
    double damping_ratio() const { return xi_; }

    /// The damping ratio at which this law (Hertz spring, c_n ~ delta^{1/4})
    /// restitutes e when tension is allowed:
    /// xi = sqrt(5/6) (-ln e) / sqrt(ln^2 e + pi^2) (the relation LIGGGHTS
    /// and EDEM use; exact for this law, checked by integration in the tests).
    /// With tension cut off (docs/model.md §3) the restitution is slightly higher.
    static double damping_ratio_for_restitution(const double e)
    {
      if (!(e > 0.0 && e <= 1.0))
        throw std::invalid_argument("restitution coefficient " + std::to_string(e) +
                                    " must be in (0, 1]");
      const double l = std::log(e);
      return std::sqrt(5.0 / 6.0) * (-l) / std::sqrt(l * l + M_PI * M_PI);
    }

  private:
    double xi_;
  };
} // namespace hotpress::dem
