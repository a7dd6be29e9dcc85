#pragma once
// Particle store: structure of arrays (ARCHITECTURE.md 5). Radii are kept
// twice: r0, the reference radius at T0, and r = r0 (1 + alpha (T - T0)),
// recomputed from r0 whenever the temperature changes (never compounded).
// Masses are the real masses (used for density); the integrator uses the
// mass-scaled inverse masses 1/(beta m) and 1/(beta (2/5) m r0^2) (docs/model.md §6).

#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

namespace hotpress::dem
{
  struct ParticleStore
  {
    std::vector<double> x, y, z;    ///< centre [m]
    std::vector<double> vx, vy, vz; ///< velocity [m/s]
    std::vector<double> wx, wy, wz; ///< angular velocity [rad/s]
    std::vector<double> fx, fy, fz; ///< last total force [N]
    std::vector<double> tx, ty, tz; ///< last total torque [N m]
    std::vector<double> r0;         ///< reference radius at T0 [m]
    std::vector<double> r;          ///< current radius [m], r = r0 s(T) g
    /// Radius growth g >= 1 that conserves a sintered particle's mass
    /// (docs/model.md section 4.8); 1 without it.
    std::vector<double> growth;
    std::vector<double> mass;       ///< real mass [kg]
    std::vector<double> inv_mass;   ///< 1/(beta m) [1/kg]
    std::vector<double> inv_inertia;///< 1/(beta (2/5) m r0^2) [1/(kg m^2)]
    std::vector<std::uint32_t> id;  ///< index in the specimen file
    /// The reference radius with its growth, r0 g (at T0) [m].
    double grown_reference_radius(const std::size_t p) const { return r0[p] * growth[p]; }
    /// The unsintered radius r0 s(T) = r / g that contacts with the walls see:
    /// the matter mass conservation moved to the free surface does not push
    /// into the tooling (docs/model.md section 4.8) [m].
    double wall_radius(const std::size_t p) const { return r[p] / growth[p]; }
    /// sqrt(R*) of a pair from the grown reference radii, R* = a b/(a + b) (at T0).
    double sqrt_reference_reduced_radius(const std::size_t i, const std::size_t j) const
    {
      const double a = grown_reference_radius(i), b = grown_reference_radius(j);
      return std::sqrt(a * b / (a + b));
    }
    /// Sets particle p's mass-scaled inverse mass 1/(beta m) and inverse
    /// moment of inertia 1/(beta (2/5) m r0^2) (solid sphere): the one place
    /// of these expressions, so a store built at beta and one switched to it
    /// hold bitwise the same values.
    /// @p factor: a further, per-particle scaling (equal-period mass
    /// scaling, docs/model.md section 6.6; 1: none).
    void set_scaled_inertia(const std::size_t p, const double beta, const double factor = 1.0)
    {
      const double m = mass[p], b = beta * factor;
      inv_mass[p]    = 1.0 / (b * m);
      inv_inertia[p] = 1.0 / (b * 0.4 * m * r0[p] * r0[p]);
    }
    /// The mass-scaled effective mass m* = 1/(1/m_i + 1/m_j) of a pair [kg].
    double pair_effective_mass(const std::size_t i, const std::size_t j) const
    {
      return 1.0 / (inv_mass[i] + inv_mass[j]);
    }
    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie()
    {
      return std::tie(x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, tx, ty, tz, r0, r, growth, mass,
                      inv_mass, inv_inertia, id);
    }

    std::size_t size() const { return x.size(); }

    /// Appends a particle at rest.
    void add(double px, double py, double pz, double radius0, double density, double mass_scaling,
             std::uint32_t identifier);
    /// Reorders all arrays by @p order (new index k holds old order[k]).
    void permute(const std::vector<std::uint32_t> &order);
    double total_mass() const;
  };
} // namespace hotpress::dem
