// DemSystem: the forces of the particle-pair contacts, parallel over
// contacts. Each contact: its kinematics (contact_kinematics.h) from the
// committed particle state, then the law of its state: Kelvin-Voigt
// (kelvin_voigt.h) for a contact that never bonded or whose bond broke,
// Maxwell sintering (maxwell_sintering.h) for a bond (docs/model.md §3, §4).

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <array>
#include <cmath>

namespace hotpress::dem
{
  template <bool Sintering, bool Scatter>
  void DemSystem::compute_pair_forces(const double dt)
  {
    const std::size_t n_pairs = pairs_.size();
    const auto *__restrict X = particles_.x.data(), *__restrict Y = particles_.y.data(),
                           *__restrict Z = particles_.z.data();
    const auto *__restrict VX = particles_.vx.data(), *__restrict VY = particles_.vy.data(),
                           *__restrict VZ = particles_.vz.data();
    const auto *__restrict WX = particles_.wx.data(), *__restrict WY = particles_.wy.data(),
                           *__restrict WZ = particles_.wz.data();
    const auto *__restrict R = particles_.r.data();
    PairContacts &P = pairs_;
    double *__restrict FX = particles_.fx.data(), *__restrict FY = particles_.fy.data(),
                       *__restrict FZ = particles_.fz.data();
    double *__restrict TX = particles_.tx.data(), *__restrict TY = particles_.ty.data(),
                       *__restrict TZ = particles_.tz.data();

    const double E_star = E_star_pp_, G_star = G_star_pp_;
    const double sqrt_s = sqrt_scale_, s = radius_scale_;
    const double kt_ratio   = parameters_.contact.tangential_ratio;
    const bool   flowing    = diffusion_active_;
    const double D_eff      = D_eff_;
    const double visc_t     = parameters_.sintering.tangential_viscosity_fraction;
    const double w_act      = activation_reached_; // smooth activation weight (docs/model.md section 4.10)
    const KelvinVoigt       law     = pair_law_;
    const MaxwellSintering *maxwell = maxwell_.get();
    // the contacts the contact kernel already computed this step (pair_kernel.cc)
    const std::uint8_t *__restrict done = kernel_pass_ ? kernel_done_.data() : nullptr;

    // the bonds formed and broken, counted by each thread, then summed
    using Counts = std::array<std::uint64_t, 2>;
    // (scattering the forces as they are computed: one thread)
    const Counts counts = reduce_thread_shares(Scatter ? 1 : threads_, n_pairs, Counts{0, 0},
                                               [&](const std::size_t begin, const std::size_t end) {
      std::uint64_t formed = 0, broken_count = 0;
      for (std::size_t k = begin; k < end; ++k)
        {
          if (done && done[k])
            continue;
          const std::uint32_t  i = P.i[k], j = P.j[k];
          const PairSeparation sep = pair_separation({X[i], Y[i], Z[i]}, R[i], {X[j], Y[j], Z[j]}, R[j]);
          std::uint8_t flags = P.flags[k];
          bool was_bonded = Sintering && (flags & PairContacts::bonded);
          // a bond pulled apart beyond the separation limit breaks (docs/model.md
          // section 4.7): like a contact out of touch, its history is forgotten
          if (was_bonded && sep.separated() && maxwell->pulled_apart(sep.overlap(), s))
            was_bonded = false, ++broken_count;
          if (!was_bonded && sep.separated())
            {
              // out of contact: history is forgotten (a new contact starts afresh)
              if (flags)
                {
                  P.flags[k] = 0;
                  P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                  if constexpr (Sintering)
                    P.maxwell.set(k, MaxwellState{});
                }
              if constexpr (!Scatter)
                {
                  P.fx[k] = P.fy[k] = P.fz[k] = 0.0;
                  P.cx[k] = P.cy[k] = P.cz[k] = 0.0;
                }
              P.fn[k] = 0.0;
              continue;
            }
          const ContactKinematics c = pair_kinematics(sep, R[i], R[j],
                                                      {{VX[i], VY[i], VZ[i]}, {WX[i], WY[i], WZ[i]}},
                                                      {{VX[j], VY[j], VZ[j]}, {WX[j], WY[j], WZ[j]}});
          const double delta  = c.delta;
          const double sqrt_R = P.sqrt_R0[k] * sqrt_s; // sqrt(R*), R* = R*0 s
          const double m_star = P.m_star[k];

          double Fn = 0.0;
          Vec3d  Ft{0.0, 0.0, 0.0};
          bool   bonded = was_bonded;
          bool   broken = Sintering && (flags & PairContacts::broken);
          // overlap the Kelvin-Voigt law sees: a broken bond touches about its offset
          double delta_kv = delta;
          if constexpr (Sintering)
            {
              if (broken)
                delta_kv = MaxwellSintering::broken_bond_overlap(P.maxwell.get(k), delta, s);
              if (!bonded && flowing && delta_kv > 0.0)
                {
                  // KV -> Maxwell: bond with the spring at the current Hertz force
                  const MaxwellState old = P.maxwell.get(k);
                  P.maxwell.set(k, MaxwellSintering::bond(sqrt_R * sqrt_R, delta, s,
                                                          broken ? old.delta_v : 0.0,
                                                          broken ? old.neck_law : 0.0));
                  if (w_act < 1.0 && !broken)
                    {
                      // smooth activation (docs/model.md section 4.10): the bond keeps the
                      // contact's friction spring and fades it out as the driving
                      // force comes in; with a tangential viscosity the element
                      // starts from the spring's force F_t0 = -k_t s instead
                      if (visc_t > 0.0)
                        {
                          const double a_H = HertzNormal::contact_radius_from_sqrt(sqrt_R, delta);
                          const double k_t =
                            law.tangential_stiffness(G_star, a_H, KelvinVoigt::normal_stiffness(E_star, a_H));
                          P.sx[k] *= -k_t, P.sy[k] *= -k_t, P.sz[k] *= -k_t;
                        }
                    }
                  else
                    P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                  bonded = true, broken = false;
                  ++formed;
                }
              if (bonded)
                {
                  MaxwellState  st   = P.maxwell.get(k);
                  const double  rbar = 2.0 * sqrt_R * sqrt_R; // rbar = 2 r_i r_j/(r_i + r_j) = 2 R*
                  const double  bound = maxwell->neck_cap(rbar, std::min(R[i], R[j]));
                  const auto res = maxwell->step(st, delta, c.vn, dt, E_star, sqrt_R, rbar, bound,
                                                 m_star, D_eff, flowing, s, w_act);
                  Fn = res.normal_force;
                  if (maxwell->breaks(st, res, flowing, s))
                    {
                      // the bond breaks: Kelvin-Voigt about the kept viscous offset
                      bonded = false, broken = true;
                      ++broken_count;
                      P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                      delta_kv = MaxwellSintering::broken_bond_overlap(st, delta, s);
                    }
                  else if (visc_t > 0.0 && flowing && !st.capped)
                    {
                      // optional tangential Maxwell element (force history in s):
                      // eta_t = fraction * pi a^4/(8 D_eff), k_t = ratio * k,
                      // F_t(n+1) = F_t(n) e - eta_t v_t (1 - e), e = exp(-k_t dt/eta_t)
                      const Vec3d  F0 = rotate_into_tangent_plane({P.sx[k], P.sy[k], P.sz[k]}, c.n);
                      const double eta_t = visc_t * MaxwellSintering::viscosity(st.neck * s, D_eff);
                      Ft = MaxwellSintering::relax(F0, eta_t, kt_ratio * res.stiffness, c.vt, dt);
                      P.sx[k] = Ft.x, P.sy[k] = Ft.y, P.sz[k] = Ft.z;
                    }
                  else if (w_act < 1.0 && visc_t == 0.0)
                    {
                      // the friction spring of the Kelvin-Voigt contact, fading out as
                      // the driving force comes in: F_t = (1 - phi) F_t,KV, the spring
                      // at the elastic overlap's stiffness, capped by mu F_M
                      const double a_H = HertzNormal::contact_radius_from_sqrt(sqrt_R, std::max(st.delta_e, 0.0));
                      const double k_t = law.tangential_stiffness(G_star, a_H, KelvinVoigt::normal_stiffness(E_star, a_H));
                      Vec3d        spring{P.sx[k], P.sy[k], P.sz[k]};
                      bool         sliding = false;
                      if (k_t > 0.0)
                        {
                          const Vec3d  F = law.friction().update(spring, c.n, c.vt, dt, k_t, m_star,
                                                                 std::max(res.spring_force, 0.0), sliding);
                          const double w = 1.0 - w_act;
                          Ft = {w * F.x, w * F.y, w * F.z};
                        }
                      P.sx[k] = spring.x, P.sy[k] = spring.y, P.sz[k] = spring.z;
                    }
                  else if (visc_t == 0.0)
                    P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                  P.maxwell.set(k, st);
                }
            }
          if (!bonded)
            {
              if (delta_kv > 0.0)
                {
                  // Kelvin-Voigt: Hertz + damping, no tension, Coulomb friction
                  const double a_H = HertzNormal::contact_radius_from_sqrt(sqrt_R, delta_kv); // sqrt(R* delta)
                  Vec3d        spring{P.sx[k], P.sy[k], P.sz[k]};
                  const KelvinVoigt::Force f =
                    law.force(c, delta_kv, a_H, {E_star, G_star, m_star}, spring, dt);
                  Fn = f.normal, Ft = f.tangential;
                  P.sx[k] = spring.x, P.sy[k] = spring.y, P.sz[k] = spring.z;
                }
              else
                {
                  // touching geometrically, but not about the broken surfaces: no force
                  P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                }
            }
          P.flags[k] = static_cast<std::uint8_t>((delta > 0.0 ? PairContacts::touching : 0) |
                                                 (bonded ? PairContacts::bonded : 0) |
                                                 (broken ? PairContacts::broken : 0));
          // force on i: -F_n n + F_t; torque arms: l_i n x F_t on i, l_j n x F_t on j
          const double nx = c.n.x, ny = c.n.y, nz = c.n.z, li = c.l_i, lj = c.l_j;
          const double fx = -Fn * nx + Ft.x, fy = -Fn * ny + Ft.y, fz = -Fn * nz + Ft.z;
          const double cx = ny * Ft.z - nz * Ft.y, cy = nz * Ft.x - nx * Ft.z, cz = nx * Ft.y - ny * Ft.x;
          P.fn[k] = Fn;
          if constexpr (Scatter)
            {
              FX[i] += fx, FY[i] += fy, FZ[i] += fz;
              TX[i] += li * cx, TY[i] += li * cy, TZ[i] += li * cz;
              FX[j] -= fx, FY[j] -= fy, FZ[j] -= fz;
              TX[j] += lj * cx, TY[j] += lj * cy, TZ[j] += lj * cz;
            }
          else
            {
              P.fx[k] = fx, P.fy[k] = fy, P.fz[k] = fz;
              P.cx[k] = cx, P.cy[k] = cy, P.cz[k] = cz;
              P.li[k] = li, P.lj[k] = lj;
            }
        }
      return Counts{formed, broken_count};
    }, [](const Counts &a, const Counts &b) { return Counts{a[0] + b[0], a[1] + b[1]}; });
    counters_.bonds_formed += counts[0], counters_.bonds_broken += counts[1];
  }

  // the four loops step() dispatches to
  template void DemSystem::compute_pair_forces<true, true>(double);
  template void DemSystem::compute_pair_forces<false, true>(double);
  template void DemSystem::compute_pair_forces<true, false>(double);
  template void DemSystem::compute_pair_forces<false, false>(double);
} // namespace hotpress::dem
