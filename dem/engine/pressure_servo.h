#pragma once
// Pressure control of the upper punch (docs/model.md §7): the punch moves so that
// the mean axial stress the particles exert on it follows the prescribed
// history. A proportional servo whose gain is normalised by the current
// stiffness of the punch contacts (as in PFC's wall servo):
//
//   dz = alpha (sigma_target - sigma_f) A / sum(k_n),   v = -dz/dt,
//
// so that alpha is the fraction of the stress error the punch contacts alone
// would remove in one step. The specimen behind those contacts is softer
// (springs in series), so the real correction per step is smaller than
// alpha: for 0 < alpha <= 1 the approach is monotone, without the overshoot
// that would show in the density curve. sigma_f is the measured stress
// low-pass filtered over tau_f (a few contact periods): with mass scaling,
// single rattling particles at the punch carry large stress spikes that an
// unfiltered servo would feed back into the packing as jitter. Out of
// contact the punch approaches at a fixed speed; the speed is always capped.
// Positive stress is compressive; the upper punch moves down (-z) to compress.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  struct PressureServoParameters
  {
    double gain           = 0.5;     ///< alpha in (0, 1]
    double max_speed      = 1.0e-7;  ///< [m/s] cap on the punch speed
    double loading_max_speed = 2.5e-8; ///< [m/s] cap while the specimen is loaded (quasi-static loading)
    double approach_speed = 2.0e-8;  ///< [m/s] speed while out of contact
    double filter_time    = 2.0;     ///< tau_f of the stress filter [s]; 0: off
  };

  class PressureServo
  {
  public:
    explicit PressureServo(const PressureServoParameters &p) : p_(p)
    {
      if (!(p.gain > 0.0 && p.gain <= 1.0))
        throw std::invalid_argument("pressure servo: gain = " + std::to_string(p.gain) +
                                    " must be in (0, 1]");
      if (!(p.max_speed > 0.0) || !(p.approach_speed > 0.0) || !(p.loading_max_speed > 0.0))
        throw std::invalid_argument("pressure servo: speeds must be > 0");
      if (!(p.filter_time >= 0.0))
        throw std::invalid_argument("pressure servo: filter time must be >= 0");
    }

    /// Velocity of the upper punch (along +z) for the next step, from the
    /// stress measured in the last step (updates the filter); @p loading
    /// selects the loading stage's speed cap.
    double velocity(const double target_stress, const double measured_stress,
                    const double contact_stiffness, const double area, const double dt,
                    const bool loading = false, const double filter_scale = 1.0)
    {
      // first-order low-pass filter, exact for a stress constant over the
      // step; its time follows the contact periods (x sqrt(beta/beta0) when
      // the masses are made heavier, docs/model.md section 6.6)
      const double tau = p_.filter_time * filter_scale;
      const double w   = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
      filtered_ += w * (measured_stress - filtered_);
      double v;
      if (contact_stiffness > 0.0)
        v = -p_.gain * (target_stress - filtered_) * area / contact_stiffness / dt;
      else
        v = target_stress > 0.0 ? -p_.approach_speed : 0.0;
      const double cap = loading ? std::min(p_.loading_max_speed, p_.max_speed) : p_.max_speed;
      return std::clamp(v, -cap, cap);
    }

    double filtered_stress() const { return filtered_; }
    void   set_filtered_stress(const double s) { filtered_ = s; }
    const PressureServoParameters &parameters() const { return p_; }

  private:
    PressureServoParameters p_;
    double                  filtered_ = 0.0;
  };
} // namespace hotpress::dem
