#pragma once
// Maxwell viscoelastic sintering contact (docs/model.md §4): an elastic spring in
// series with a viscous dashpot (the Maxwell element), in parallel with the
// attractive sintering driving force.
//
//   F_n = F_M + F_d - F_s         net normal force, compressive positive
//   F_M = F_e(delta_e) = eta * d(delta_v)/dt,   delta = delta_e + delta_v
//   F_s = pi gamma_s [4 rbar (1 - cos(Psi/2)) + a sin(Psi/2)]   (attractive)
//   eta = pi a^4 / (8 D_eff),  D_eff = D_gb delta_gb Omega / (k_B T)
//   da/dt = rbar * d(delta)/dt / a,  a0 = sqrt(rbar delta0 / 2) = sqrt(R* delta0),
//   capped at a_max = rbar sin(Psi/2)
// with rbar = 2 r_i r_j/(r_i + r_j) = 2 R*, and F_d = c_n d(delta_e)/dt the
// damping of the elastic rate (docs/model.md §4).
// Conventions: see hertz_normal.h.
//
// Choices where the model leaves a detail open (collected in docs/model.md §4,
// "Choices in hotpress"):
//  * The spring is Hertz in the elastic overlap, extended as an odd function
//    into tension, F_e(delta_e) = sign(delta_e) (4/3) E* sqrt(R*) |delta_e|^{3/2},
//    so that a bonded contact can carry tension (docs/model.md §4, cooling) with a
//    smooth, monotone spring law.
//  * Update of the element over a step: exponential integration of
//    dF_M/dt = k (delta_dot - F_M/eta) with the tangent stiffness k frozen at
//    the step's midpoint elastic overlap:
//      F_M(n+1) = eta delta_dot + (F_M(n) - eta delta_dot) exp(-k dt/eta).
//    F_M(n+1) is a convex combination of F_M(n) and the viscous limit
//    eta*delta_dot, so the update is L-stable and cannot overshoot or ring for
//    any dt/tau (tau = eta/k); for dt << tau it reduces to the elastic
//    increment k*d(delta). The elastic overlap is recovered by inverting the
//    spring, and the viscous overlap is the rest.
//  * Neck growth uses the largest overlap reached since bonding, so
//    a^2 = a0^2 + 2 rbar (delta_max - delta0): exactly da/dt = rbar
//    d(delta)/dt / a while the contact approaches, and a neck never shrinks
//    (elastic vibrations do not ratchet it up or wear it down).
//  * When diffusion stops (T < T_act on cooling, or the neck reached a_max)
//    the viscous overlap freezes and the contact is elastic about it; the
//    capillary force F_s is kept (with the neck frozen), so the net force is
//    continuous at the freeze. (The authors' code drops F_s at a_max, a jump
//    of F_s that docs/model.md §4 asks to avoid; its effect on density is < 1e-3.)
//  * A bond can break only when diffusion is frozen (cooled below T_act, or
//    capped): while it flows, tension relaxes viscously. It breaks when the
//    tension in the spring, -(F_M + F_d), exceeds sigma_b pi a^2; the
//    capillary force F_s is the neck's own surface tension, which
//    compresses the neck rather than loading it, so it is not counted. A
//    broken contact keeps its viscous offset: its broken, flattened surfaces
//    touch elastically (Kelvin-Voigt) about delta_v.

#include "dem/contact/fast_math.h"
#include "dem/contact/normal_damping.h"
#include "dem/contact/vec3d.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  /// Per-contact Maxwell state (history), committed once per accepted step.
  /// The geometric lengths (viscous overlap, neck, largest overlap) are
  /// stored at the reference temperature, in units of r0: they are part of
  /// the particles' shape and expand and contract with them,
  /// length(T) = s(T) length_ref, s = r(T)/r0. Without this, cooling a
  /// sintered body would pull its necks apart by alpha dT delta_v (a
  /// spurious tension). The elastic overlap is a deformation, stored as is.
  struct MaxwellState
  {
    double delta_v   = 0.0; ///< viscous overlap at T0 [m]
    double delta_e   = 0.0; ///< elastic overlap [m]
    double neck      = 0.0; ///< neck radius a at T0, within its bound (neck_cap()) [m]
    double delta_max = 0.0; ///< largest overlap since bonding, at T0 [m]
    double neck_law  = 0.0; ///< the growth law's neck at T0, up to rbar sin(Psi/2) [m]
    bool   capped    = false; ///< the growth law's neck reached rbar sin(Psi/2): sintering of this contact ended
  };

  /// The bound on a neck (docs/model.md section 4.9).
  enum class NeckLimit
  {
    smaller_particle, ///< a_max = min(r_i, r_j) sin(Psi/2): a neck never outgrows the smaller particle
    reference         ///< a_max = rbar sin(Psi/2), rbar = 2 r_i r_j/(r_i + r_j) (the reference's rule)
  };

  struct MaxwellSinteringParameters
  {
    double surface_energy  = 1.57;                    ///< gamma_s [J/m^2]
    double dihedral_angle  = 145.0 * M_PI / 180.0;    ///< Psi [rad]
    double bond_strength   = 100.0e6;                 ///< sigma_b [Pa]
    double damping_ratio   = 0.3;                     ///< xi of the elastic rate
    NeckLimit neck_limit   = NeckLimit::smaller_particle;
    double separation_limit = 0.3e-6;                 ///< gap that breaks a bond, at T0 [m]
  };

  class MaxwellSintering
  {
  public:
    explicit MaxwellSintering(const MaxwellSinteringParameters &p)
      : p_(validated(p)), damping_(p.damping_ratio), half_sin_(std::sin(0.5 * p.dihedral_angle)),
        c_r_(M_PI * p.surface_energy * 4.0 * (1.0 - std::cos(0.5 * p.dihedral_angle))),
        c_a_(M_PI * p.surface_energy * std::sin(0.5 * p.dihedral_angle))
    {}

    const MaxwellSinteringParameters &parameters() const { return p_; }

    /// F_s = pi gamma_s [4 rbar (1 - cos(Psi/2)) + a sin(Psi/2)] [N].
    double driving_force(const double rbar, const double a) const { return c_r_ * rbar + c_a_ * a; }
    /// a_max = rbar sin(Psi/2) [m] (the reference's bound).
    double max_neck(const double rbar) const { return rbar * half_sin_; }
    /// The bound on the neck of a contact between radii r_i, r_j (rbar = 2 r_i r_j/(r_i + r_j)):
    /// min(r_i, r_j) sin(Psi/2), or rbar sin(Psi/2) with NeckLimit::reference [m].
    /// The bound limits the neck's size (viscosity, driving force, strength);
    /// the sintering of the contact ends where the growth law's neck reaches
    /// rbar sin(Psi/2), as in the reference (docs/model.md section 4.9).
    double neck_cap(const double rbar, const double r_small) const
    {
      return p_.neck_limit == NeckLimit::reference ? max_neck(rbar) : r_small * half_sin_;
    }
    /// Whether a bond at overlap @p delta (< 0: a gap) is pulled apart beyond
    /// the separation limit (scaled with r(T)/r0 = @p scale): it breaks and
    /// its history is dropped (docs/model.md section 4.7).
    bool pulled_apart(const double delta, const double scale) const
    {
      return -delta > p_.separation_limit * scale;
    }
    /// Tensile force that breaks the bond, sigma_b pi a^2 [N].
    double bond_capacity(const double a) const { return p_.bond_strength * M_PI * a * a; }

    /// eta = pi a^4 / (8 D_eff) [N s/m]; D_eff in m^5/(N s). Written as a^4
    /// times pi/(8 D_eff), a factor the force loop hoists: one division a
    /// run of contacts instead of one each.
    static double viscosity(const double a, const double D_eff)
    {
      const double a2 = a * a;
      return a2 * a2 * (M_PI / (8.0 * D_eff));
    }
    /// a0 = sqrt(rbar delta0 / 2) = sqrt(R* delta0): the Hertz contact radius.
    static double initial_neck(const double R_star, const double delta0)
    {
      return std::sqrt(R_star * std::max(delta0, 0.0));
    }

    /// Odd Hertz spring: F_e = sign(d) (4/3) E* sqrt(R*) |d|^{3/2} [N].
    static double spring_force(const double E_star, const double sqrt_R, const double d)
    {
      const double ad = std::fabs(d);
      return std::copysign((4.0 / 3.0) * E_star * sqrt_R * ad * std::sqrt(ad), d);
    }
    /// Tangent stiffness 2 E* sqrt(R* |d|) [N/m].
    static double spring_stiffness(const double E_star, const double sqrt_R, const double d)
    {
      return 2.0 * E_star * sqrt_R * std::sqrt(std::fabs(d));
    }
    /// Inverse of spring_force: the elastic overlap carrying F.
    static double spring_overlap(const double E_star, const double sqrt_R, const double F)
    {
      const double x = 0.75 * std::fabs(F) / (E_star * sqrt_R);
      return std::copysign(cbrt_fast(x * x), F); // = |x|^{2/3} (relative error <= 1e-15)
    }

    /// Elastic energy of the odd Hertz spring, (2/5) |F_e d| [J].
    static double spring_energy(const double E_star, const double sqrt_R, const double d)
    {
      return 0.4 * std::fabs(spring_force(E_star, sqrt_R, d) * d);
    }

    /// The overlap that the Kelvin-Voigt law of a broken bond sees: its
    /// broken, flattened faces touch about the kept viscous offset,
    /// delta_KV = delta - delta_v(T0) s (s = r(T)/r0) [m].
    static double broken_bond_overlap(const MaxwellState &st, const double delta,
                                      const double scale)
    {
      return delta - st.delta_v * scale;
    }

    /// Exponential (L-stable) update of a Maxwell element with spring
    /// stiffness k and viscosity eta, driven at the overlap rate delta_dot
    /// over dt, from force F0. Exact for constant k, eta, delta_dot.
    /// Written as F0 e + eta delta_dot (1 - e) with 1 - e = -expm1(-k dt/eta), so
    /// that a nearly rigid dashpot (eta -> inf, at the onset of diffusion) gives the
    /// elastic increment k delta_dot dt without cancellation; eta = inf gives it exactly.
    static double relax(const double F0, const double eta, const double k,
                        const double delta_dot, const double dt)
    {
      const double f = flowed(eta, k, dt); // 1 - e
      // (both computed, one selected: the contact kernel runs this on vector lanes)
      return eta < INFINITY ? F0 * (1.0 - f) + eta * delta_dot * f
                            : F0 + k * delta_dot * dt; // no diffusion: the spring alone
    }
    /// The same element in the tangent plane (the optional tangential
    /// viscous resistance of a bond): the force opposes the tangential
    /// velocity v_t of i relative to j, dF/dt = -k v_t - (k/eta) F, so
    /// F(n+1) = F(n) e - eta v_t (1 - e), e = exp(-k dt/eta), per component
    /// (relax() at the rate -v_t).
    static Vec3d relax(const Vec3d &F0, const double eta, const double k, const Vec3d &vt,
                       const double dt)
    {
      if (!(eta < INFINITY))
        return {F0.x - k * vt.x * dt, F0.y - k * vt.y * dt, F0.z - k * vt.z * dt};
      const double f = flowed(eta, k, dt), e = 1.0 - f;
      return {F0.x * e - eta * vt.x * f, F0.y * e - eta * vt.y * f, F0.z * e - eta * vt.z * f};
    }
    /// exp(-dt/tau) with tau = eta/k (0 for eta = 0: a dashpot without viscosity).
    static double decay(const double eta, const double k, const double dt)
    {
      return 1.0 - flowed(eta, k, dt);
    }
    /// 1 - exp(-dt/tau), accurate for dt << tau [-].
    static double flowed(const double eta, const double k, const double dt)
    {
      const double h = eta > 0.0 ? k * dt / eta : INFINITY; // dt / tau
      return one_minus_exp_neg(h);
    }

    struct Result
    {
      double normal_force; ///< F_M + F_d - F_s, compressive positive [N]
      double spring_force; ///< F_M [N]
      double damping_force;///< F_d [N]
      double driving_force;///< F_s [N]
      double stiffness;    ///< tangent spring stiffness used [N/m]
    };

    /// One step of a bonded contact at current overlap @p delta.
    /// @p flowing: diffusion active (T >= T_act); a capped contact never flows.
    /// @p delta_dot: kinematic overlap rate (damping of a frozen contact).
    /// @p scale: s = r(T)/r0, which converts the stored geometric lengths.
    /// @p bound: the bound on the neck in current lengths (neck_cap()).
    /// @p weight: the fraction of the driving force switched on (smooth
    /// activation, docs/model.md §4; 1: in full).
    Result step(MaxwellState &st, const double delta, const double delta_dot, const double dt,
                const double E_star, const double sqrt_R, const double rbar, const double bound,
                const double m_star, const double D_eff, const bool flowing,
                const double scale = 1.0, const double weight = 1.0) const
    {
      double     capped = st.capped ? 1.0 : 0.0;
      const auto r = step_fields(st.delta_v, st.delta_e, st.neck, st.delta_max, st.neck_law, capped,
                                 delta, delta_dot, dt, E_star, sqrt_R, rbar, bound, m_star, D_eff,
                                 flowing, scale, weight);
      st.capped = capped != 0.0;
      return r;
    }
    /// step() on the fields of a MaxwellState, as stored (geometric lengths at
    /// T0): the form the contact kernel (dem/engine/pair_kernel.cc) calls with
    /// the fields of a contact in scalars, which the compiler keeps in vector
    /// registers (a MaxwellState record it would keep in memory). @p capped is
    /// 1 or 0 (MaxwellStore::capped): GCC 12 vectorises selects of doubles,
    /// not of bools.
    HOTPRESS_LANE Result step_fields(double &delta_v, double &delta_e, double &neck, double &delta_max,
                       double &neck_law, double &capped, const double delta, const double delta_dot,
                       const double dt, const double E_star, const double sqrt_R, const double rbar,
                       const double bound, const double m_star, const double D_eff,
                       const bool flowing, const double scale = 1.0, const double weight = 1.0) const
    {
      // the state in current lengths
      double dv = delta_v * scale, nk = neck * scale, dm = delta_max * scale, nl = neck_law * scale;
      const Result r = step_current(dv, delta_e, nk, dm, nl, capped, delta, delta_dot, dt, E_star,
                                    sqrt_R, rbar, bound, m_star, D_eff, flowing, weight);
      const double inv = 1.0 / scale;
      delta_v = dv * inv, neck = nk * inv, delta_max = dm * inv, neck_law = nl * inv;
      return r;
    }

    /// The tensile spring force at which the bond breaks, if it can now (frozen).
    bool breaks(const MaxwellState &st, const Result &r, const bool flowing, const double scale) const
    {
      return breaks(st.neck, st.capped ? 1.0 : 0.0, r, flowing, scale);
    }
    /// The same from the fields: the neck (at T0) and whether it is capped (1 or 0).
    bool breaks(const double neck, const double capped, const Result &r, const bool flowing,
                const double scale) const
    {
      // frozen (1) or flowing (0) as a factor of the tension, which a flowing
      // bond never exceeds the capacity (>= 0) with: the same test as a
      // condition, which GCC 12 folds into bool selects it cannot vectorise
      const double frozen = flowing ? capped : 1.0;
      const double a      = neck * scale;
      return frozen * -(r.spring_force + r.damping_force) > bond_capacity(a);
    }

  private:
    // Branch-free: the flowing and the frozen update are both computed and one
    // is selected per contact, so that the contact kernel (dem/engine/pair_kernel.cc)
    // runs this on whole vector registers; the scalar path calls the same code.
    HOTPRESS_LANE Result step_current(double &delta_v, double &delta_e, double &neck, double &delta_max,
                        double &neck_law, double &capped, const double delta, const double delta_dot,
                        const double dt, const double E_star, const double sqrt_R, const double rbar,
                        const double bound, const double m_star, const double D_eff,
                        const bool flowing, const double weight) const
    {
      // (the conditions combined with & and |, not && and ||: plain lane masks)
      const bool   flow  = flowing & (capped == 0.0);
      const double neck0 = std::min(neck_law, bound);
      // flowing: the element over the step, at the tangent stiffness of the
      // step's midpoint elastic overlap
      const double delta_prev = delta_e + delta_v;
      const double d_delta    = delta - delta_prev;
      const double inv_dt     = 1.0 / dt; // hoisted by the force loop
      const double rate       = d_delta * inv_dt;
      const double k_flow     = spring_stiffness(E_star, sqrt_R, delta_e + 0.5 * d_delta);
      const double F0         = spring_force(E_star, sqrt_R, delta_e);
      const double eta        = viscosity(neck0, D_eff);
      const double F1         = relax(F0, eta, k_flow, rate, dt);
      const double de1        = spring_overlap(E_star, sqrt_R, F1);
      // frozen flow: elastic about the viscous offset
      const double de_frozen = delta - delta_v;
      const double F_frozen  = spring_force(E_star, sqrt_R, de_frozen);
      const double k_frozen  = spring_stiffness(E_star, sqrt_R, de_frozen);
      // neck growth while flowing, from the largest overlap reached:
      // a^2 += 2 rbar d(delta_max), up to rbar sin(Psi/2), where sintering of
      // this contact ends (the equilibrium neck)
      const bool   grows = flow & (delta > delta_max);
      const double a2    = neck_law * neck_law + 2.0 * rbar * (delta - delta_max);
      const double a_end = max_neck(rbar);
      const bool   caps  = grows & (a2 >= a_end * a_end);
      const double law   = caps ? a_end : grows ? std::sqrt(std::max(a2, 0.0)) : neck_law;

      Result r;
      r.spring_force           = flow ? F1 : F_frozen;
      r.stiffness              = flow ? k_flow : k_frozen;
      const double damped_rate = flow ? (de1 - delta_e) * inv_dt : delta_dot; // c_n d(delta_e)/dt; frozen: d(delta)/dt
      delta_e                  = flow ? de1 : de_frozen;
      delta_v                  = flow ? delta - de1 : delta_v;
      delta_max                = grows ? delta : delta_max;
      neck_law                 = law;
      capped                   = caps ? 1.0 : capped;
      neck                     = grows ? std::min(law, bound) : neck0;
      r.damping_force          = damping_.force(m_star, r.stiffness, damped_rate);
      r.driving_force          = weight * driving_force(rbar, neck);
      r.normal_force           = r.spring_force + r.damping_force - r.driving_force;
      return r;
    }

  public:

    /// Bond a contact at overlap delta (KV -> Maxwell transition): the spring
    /// starts from the current Hertz force (delta_v = 0, delta_e = delta).
    /// A contact whose bond broke earlier keeps its viscous offset:
    /// @p delta_v_ref (at T0) and its neck @p neck_ref (at T0), if larger.
    static MaxwellState bond(const double R_star, const double delta, const double scale = 1.0,
                             const double delta_v_ref = 0.0, const double neck_ref = 0.0)
    {
      MaxwellState s;
      const double dv = delta_v_ref * scale;
      s.delta_e   = delta - dv;
      s.delta_v   = delta_v_ref;
      s.neck_law  = std::max(initial_neck(R_star, s.delta_e) / scale, neck_ref);
      s.neck      = s.neck_law; // bounded at the first step
      s.delta_max = delta / scale;
      s.capped    = false;
      return s;
    }

  private:
    static const MaxwellSinteringParameters &validated(const MaxwellSinteringParameters &p)
    {
      if (!(p.surface_energy > 0.0))
        throw std::invalid_argument("MaxwellSintering: surface energy gamma_s = " +
                                    std::to_string(p.surface_energy) + " J/m^2 must be > 0");
      if (!(p.dihedral_angle > 0.0) || !(p.dihedral_angle < M_PI))
        throw std::invalid_argument("MaxwellSintering: dihedral angle Psi = " +
                                    std::to_string(p.dihedral_angle * 180.0 / M_PI) +
                                    " deg must be in (0, 180)");
      if (!(p.bond_strength >= 0.0))
        throw std::invalid_argument("MaxwellSintering: bond strength = " +
                                    std::to_string(p.bond_strength) + " Pa must be >= 0");
      if (!(p.separation_limit > 0.0))
        throw std::invalid_argument("MaxwellSintering: bond separation limit = " +
                                    std::to_string(p.separation_limit) + " m must be > 0");
      if (!(p.damping_ratio >= 0.0 && p.damping_ratio <= 1.0))
        throw std::invalid_argument("MaxwellSintering: damping ratio = " +
                                    std::to_string(p.damping_ratio) + " must be in [0, 1]");
      return p;
    }

    MaxwellSinteringParameters p_;
    NormalDamping              damping_; ///< c_n = 2 xi sqrt(m* k) of the elastic rate
    double                     half_sin_, c_r_, c_a_;
  };
} // namespace hotpress::dem
