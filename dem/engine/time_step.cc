// DemSystem: the stable time step dt = C / max omega over the contacts, with
// the stiffnesses of the laws that act on them (docs/model.md §6:
// dt = C min sqrt(m*/k), recomputed as the stiffness changes).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <algorithm>
#include <cmath>

namespace hotpress::dem
{
  double DemSystem::stable_time_step() const
  {
    // For each contact: the normal mode k_n/m* and the tangential-rotational
    // mode k_t (1/m* + l_i^2/I_i + l_j^2/I_j); dt = C / sqrt(max omega^2).
    const ParticleStore &Pp = particles_;
    const PairContacts  &P  = pairs_;
    const double kt_ratio = parameters_.contact.tangential_ratio;
    // (each thread its share of the contacts; a maximum and a count, exact in any order)
    struct Modes
    {
      double      w2max    = 0.0;
      std::size_t touching = 0;
    };
    const Modes pairs = reduce_thread_shares(
      threads_, P.size(), Modes{},
      [&](const std::size_t begin, const std::size_t end) {
        double      w2max    = 0.0;
        std::size_t touching = 0;
        for (std::size_t k = begin; k < end; ++k)
          {
            const std::uint32_t  i = P.i[k], j = P.j[k];
            const PairSeparation sep   = pair_separation({Pp.x[i], Pp.y[i], Pp.z[i]}, Pp.r[i],
                                                         {Pp.x[j], Pp.y[j], Pp.z[j]}, Pp.r[j]);
            const double         delta = sep.overlap(); // r_i + r_j - d
            const bool   bonded = (P.flags[k] & PairContacts::bonded) && !P.maxwell.empty();
            const bool   broken = (P.flags[k] & PairContacts::broken) && !P.maxwell.empty();
            const double d_kv   = broken ? MaxwellSintering::broken_bond_overlap(P.maxwell.get(k), delta, radius_scale_)
                                         : delta;
            if (!(d_kv > 0.0) && !bonded)
              continue;
            ++touching;
            const double sqrt_R = P.sqrt_R0[k] * sqrt_scale_;
            double       k_n, k_t;
            if (bonded)
              {
                // the Maxwell spring, 2 E* sqrt(R* |delta_e|); the tangential element k_t = ratio k
                k_n = MaxwellSintering::spring_stiffness(E_star_pp_, sqrt_R, P.maxwell.delta_e[k]);
                k_t = parameters_.sintering.tangential_viscosity_fraction > 0.0 ? kt_ratio * k_n : 0.0;
              }
            else
              {
                const double a_H = HertzNormal::contact_radius_from_sqrt(sqrt_R, d_kv);
                k_n = KelvinVoigt::normal_stiffness(E_star_pp_, a_H);          // 2 E* a_H
                k_t = pair_law_.tangential_stiffness(G_star_pp_, a_H, k_n);    // 8 G* a_H or ratio k_n
              }
            const double inv_m = Pp.inv_mass[i] + Pp.inv_mass[j]; // 1/m*
            const double li = Pp.r[i], lj = Pp.r[j];
            const double rot = inv_m + li * li * Pp.inv_inertia[i] + lj * lj * Pp.inv_inertia[j];
            w2max = std::max({w2max, k_n * inv_m, k_t * rot});
          }
        return Modes{w2max, touching};
      },
      [](const Modes &a, const Modes &b) { return Modes{std::max(a.w2max, b.w2max), a.touching + b.touching}; });
    double      w2max    = pairs.w2max;
    std::size_t touching = pairs.touching;
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &C = wall_[w];
        for (std::size_t k = 0; k < C.size(); ++k)
          if (C.kn[k] > 0.0)
            {
              ++touching;
              const std::uint32_t p = C.p[k];
              const double k_t =
                wall_law_[w].tangential_stiffness_from_normal(E_star_w_[w], G_star_w_[w], C.kn[k]);
              const double r = Pp.r[p];
              w2max = std::max({w2max, C.kn[k] * Pp.inv_mass[p],
                                k_t * (Pp.inv_mass[p] + r * r * Pp.inv_inertia[p])});
            }
      }
    // floor: a contact at the reference overlap between the two smallest
    // particles, so that free flight (generation) still resolves impacts,
    // while the packing has fewer contacts per particle than the bound
    if (!(2.0 * double(touching) >= parameters_.integration.floor_coordination * double(Pp.size())))
      {
        const double r_min  = min_r0_ * radius_scale_;
        const double R_star = 0.5 * r_min;
        const double a_H    = std::sqrt(R_star * parameters_.integration.reference_overlap * r_min);
        const double k_n    = KelvinVoigt::normal_stiffness(E_star_pp_, a_H);
        const double inv_m  = 2.0 * max_inv_mass_;
        w2max = std::max(w2max, k_n * inv_m * 3.5);
      }
    const double cap = parameters_.integration.max_time_step;
    return std::min(cap, parameters_.integration.safety_factor / std::sqrt(w2max));
  }
} // namespace hotpress::dem
