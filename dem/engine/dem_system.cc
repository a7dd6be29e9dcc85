// DemSystem: set-up, temperature and the step (the order of its parts). The
// parts themselves: pair_forces.cc, wall_forces.cc, integration.cc; the time
// step: time_step.cc; save/restore: dem_state.cc; neighbour lists:
// neighbor_search.cc.

#include "dem/engine/dem_system.h"
#include "dem/engine/thread_shares.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  namespace
  {
    void check_parameters(const DemParameters &p)
    {
      auto need = [](bool ok, const std::string &msg) {
        if (!ok)
          throw std::invalid_argument("DEM parameters: " + msg);
      };
      const auto &i = p.integration;
      need(i.mass_scaling >= 1.0 && std::isfinite(i.mass_scaling),
           "mass scaling beta = " + std::to_string(i.mass_scaling) + " must be >= 1");
      need(i.safety_factor > 0.0 && i.safety_factor <= 1.0,
           "time-step safety factor = " + std::to_string(i.safety_factor) + " must be in (0, 1]");
      need(i.skin > 0.0, "neighbour skin = " + std::to_string(i.skin) + " m must be > 0");
      need(i.max_time_step > 0.0, "max time step must be > 0");
      need(i.time_step_interval >= 1, "time-step interval must be >= 1");
      need(p.contact.tangential_ratio > 0.0, "tangential stiffness ratio must be > 0");
      need(p.sintering.tangential_viscosity_fraction >= 0.0,
           "tangential viscosity fraction must be >= 0");
      NormalDamping{p.contact.damping_ratio}; // validates xi
      for (const auto *w : {&p.die_wall, &p.punch})
        {
          need(w->youngs_modulus > 0.0, "wall Young's modulus must be > 0 (inf: rigid)");
          need(w->poisson_ratio > -1.0 && w->poisson_ratio < 0.5,
               "wall Poisson's ratio must be in (-1, 0.5)");
        }
    }

    const DemParameters &checked(const DemParameters &p)
    {
      check_parameters(p);
      return p;
    }

    const material::PowderMaterial &validated(const material::PowderMaterial &m)
    {
      m.validate();
      return m;
    }

    /// The Kelvin-Voigt law of the scene's contact parameters with friction mu.
    KelvinVoigt kelvin_voigt(const ContactParameters &c, const double mu)
    {
      return KelvinVoigt(NormalDamping(c.damping_ratio), CoulombFriction(mu, c.tangential_damping_ratio),
                         c.tangential_stiffness, c.tangential_ratio);
    }
  } // namespace

  DemSystem::DemSystem(const Specimen &specimen, const material::PowderMaterial &material,
                       const DemParameters &parameters)
    : material_(validated(material)), parameters_(checked(parameters)),
      pair_law_(kelvin_voigt(parameters.contact, parameters.contact.friction)),
      wall_law_{{kelvin_voigt(parameters.contact, parameters.die_wall.friction),
                 kelvin_voigt(parameters.contact, parameters.punch.friction),
                 kelvin_voigt(parameters.contact, parameters.punch.friction)}}
  {
    if (specimen.size() == 0)
      throw std::invalid_argument("DemSystem: the specimen has no particles");
    if (specimen.size() >= (1u << 31))
      throw std::invalid_argument("DemSystem: too many particles");

    for (std::size_t k = 0; k < specimen.size(); ++k)
      particles_.add(specimen.x[k], specimen.y[k], specimen.z[k], specimen.radius[k],
                     material_.theoretical_density, parameters_.integration.mass_scaling,
                     static_cast<std::uint32_t>(k));

    // Spatial order (cells of about two mean diameters, z-major) for locality
    // of the contact loops; ParticleStore::id keeps the file order.
    {
      const std::size_t n = particles_.size();
      double            rmean = 0.0;
      for (const double r : particles_.r0)
        rmean += r / static_cast<double>(n);
      const double h  = 4.0 * rmean;
      const double x0 = *std::min_element(particles_.x.begin(), particles_.x.end());
      const double y0 = *std::min_element(particles_.y.begin(), particles_.y.end());
      const double z0 = *std::min_element(particles_.z.begin(), particles_.z.end());
      std::vector<std::uint64_t> key(n);
      for (std::size_t p = 0; p < n; ++p)
        {
          const auto cx = static_cast<std::uint64_t>((particles_.x[p] - x0) / h);
          const auto cy = static_cast<std::uint64_t>((particles_.y[p] - y0) / h);
          const auto cz = static_cast<std::uint64_t>((particles_.z[p] - z0) / h);
          key[p] = (cz << 42) | (cy << 21) | cx;
        }
      std::vector<std::uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(), order.end(),
                       [&key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
      particles_.permute(order);
    }
    max_r0_ = *std::max_element(particles_.r0.begin(), particles_.r0.end());
    min_r0_ = *std::min_element(particles_.r0.begin(), particles_.r0.end());
    {
      std::vector<double> r = particles_.r0;
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      median_r0_ = r[r.size() / 2];
    }
    if (parameters_.integration.equal_period_mass_scaling != IntegrationParameters::EqualPeriod::off)
      {
        period_radius_ = median_r0_;
        for (std::size_t p = 0; p < particles_.size(); ++p)
          particles_.set_scaled_inertia(p, parameters_.integration.mass_scaling, period_factor(p, period_radius_));
      }
    max_inv_mass_ = *std::max_element(particles_.inv_mass.begin(), particles_.inv_mass.end());
    mass_scaling_ = parameters_.integration.mass_scaling;

    if (specimen.die_radius > 0.0)
      {
        walls_.radius   = specimen.die_radius;
        walls_.z_bottom = specimen.bottom_z;
        walls_.z_top    = specimen.top_z;
      }
    else
      walls_.present = {{false, false, false}};

    const int automatic = particles_.size() < std::size_t(std::max(parameters_.integration.threads_from_particles, 0))
                            ? 1
                            : omp_get_max_threads();
    threads_ = parameters_.integration.threads > 0 ? parameters_.integration.threads : automatic;
    if (parameters_.sintering.enabled)
      maxwell_ = std::make_unique<MaxwellSintering>(MaxwellSinteringParameters{
        material_.surface_energy, material_.dihedral_angle, material_.bond_strength,
        parameters_.contact.damping_ratio, parameters_.sintering.neck_limit,
        parameters_.sintering.bond_separation_limit});
    temperature_ = -1.0; // force the first update
    set_temperature(material_.reference_temperature);
  }

  DemSystem::~DemSystem() = default;

  void DemSystem::set_friction_override(const bool frictionless)
  {
    const ContactParameters &c = parameters_.contact;
    pair_law_           = kelvin_voigt(c, frictionless ? 0.0 : c.friction);
    wall_law_[die_wall] = kelvin_voigt(c, frictionless ? 0.0 : parameters_.die_wall.friction);
    for (const unsigned w : {bottom_punch, top_punch})
      wall_law_[w] = kelvin_voigt(c, frictionless ? 0.0 : parameters_.punch.friction);
  }

  void DemSystem::set_temperature(const double T)
  {
    if (T == temperature_)
      return;
    if (!(T > 0.0) || !std::isfinite(T))
      throw std::invalid_argument("DemSystem: temperature " + std::to_string(T) +
                                  " K must be positive and finite");
    temperature_ = T;
    // thermal expansion, always from the reference radius: r = r0 (1 + alpha (T - T0)) (docs/model.md §3)
    const double s = material_.radius_scale(T);
    // and the growth g that conserves a sintered particle's mass: r = r0 s g (docs/model.md §4)
    if (s != radius_scale_ || particles_.r[0] != particles_.r0[0] * s * particles_.growth[0])
      {
        radius_scale_ = s;
        sqrt_scale_   = std::sqrt(s);
        for (std::size_t p = 0; p < particles_.size(); ++p)
          particles_.r[p] = particles_.r0[p] * s * particles_.growth[p];
      }
    // E(T), nu(T); 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j, 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j
    // (a rigid wall adds nothing) (docs/model.md §3)
    const double E = material_.E(T), nu = material_.nu(T), G = material_.G(T);
    E_star_pp_     = effective_modulus(E, nu, E, nu);
    G_star_pp_     = effective_shear_modulus(G, nu, G, nu);
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallMaterial &m = w == die_wall ? parameters_.die_wall : parameters_.punch;
        E_star_w_[w]          = effective_modulus(E, nu, m.youngs_modulus, m.poisson_ratio);
        G_star_w_[w]          = effective_shear_modulus(G, nu, m.shear_modulus(), m.poisson_ratio);
      }
    diffusion_active_ = maxwell_ && T >= material_.activation_temperature;
    // smooth activation (docs/model.md section 4.10): w = x^2 (3 - 2x), x = (T - T_act)/dT_a in [0, 1]
    // scales the diffusivity (the current w) and the driving force and the release of the
    // friction springs (the highest w reached: they do not come back on cooling)
    activation_weight_ = activation_weight(T);
    if (diffusion_active_)
      activation_reached_ = std::max(activation_reached_, activation_weight_);
    D_eff_            = material_.effective_diffusivity(T) * activation_weight_;
    // the sintering state is built the first time it can be needed
    if (diffusion_active_ && pairs_.maxwell.size() != pairs_.size())
      pairs_.maxwell.resize(pairs_.size());
  }

  double DemSystem::activation_weight(const double T) const
  {
    const double dTa = parameters_.sintering.activation_interval;
    const double x   = dTa > 0.0 ? std::clamp((T - material_.activation_temperature) / dTa, 0.0, 1.0)
                                 : (T >= material_.activation_temperature ? 1.0 : 0.0);
    return x * x * (3.0 - 2.0 * x);
  }

  double DemSystem::effective_diffusivity_at(const double T) const
  {
    return maxwell_ && T >= material_.activation_temperature
             ? material_.effective_diffusivity(T) * activation_weight(T)
             : 0.0;
  }

  DemSystem::WallMap DemSystem::wall_map() const
  {
    const DieWalls &W = walls_, &W0 = walls_ref_;
    const bool      radial = W.present[die_wall] && W0.radius > 0.0;
    const bool axial = W.present[bottom_punch] && W.present[top_punch] && W0.z_top > W0.z_bottom;
    WallMap    A;
    A.l_r  = radial ? W.radius / W0.radius : 1.0;
    A.l_z  = axial ? (W.z_top - W.z_bottom) / (W0.z_top - W0.z_bottom) : 1.0;
    A.z_b  = axial ? W.z_bottom : 0.0, A.z_b0 = axial ? W0.z_bottom : 0.0;
    A.s    = std::max(0.0, 1.0 - std::min(A.l_r, A.l_z));
    return A;
  }

  void DemSystem::update_neighbour_lists()
  {
    if (must_rebuild_)
      return rebuild_neighbours();
    const double skin  = parameters_.integration.skin;
    // radii: thermal expansion of the largest, and the growth since the build
    const double dr    = max_r0_ * std::fabs(radius_scale_ - scale_ref_) + growth_dr_;
    const double dmax  = std::sqrt(max_disp2_);
    const double dwall = std::max({std::fabs(walls_.radius - walls_ref_.radius),
                                   std::fabs(walls_.z_bottom - walls_ref_.z_bottom),
                                   std::fabs(walls_.z_top - walls_ref_.z_top)});
    // the plain bound (two particles approaching each other; a particle and
    // a wall), from the integrator's largest displacement at no cost
    if (2.0 * (dmax + dr) <= skin && dmax + dr + dwall <= skin)
      return;
    // It fails: the motion relative to the walls' own (affine) motion may
    // still keep the lists valid. With the map A carrying the walls at the
    // build onto the walls now, a particle is at x = A x_ref + u, u its
    // motion relative to the walls'. A pair not listed had d_ref >= r_i +
    // r_j + skin, and |A d| >= l |d| with l = min(l_r, l_z), so with s = max(0,
    // 1 - l) it cannot touch while
    //   u_i + u_j + 2 dr + s (r_i + r_j + skin) < skin;
    // a particle not listed for a wall had a gap >= skin, and the gap is now
    // >= l gap_ref - s r - u - dr, so it cannot touch while
    //   u + dr + s (r + skin) < skin.
    const ParticleStore &P = particles_;
    const WallMap        A = wall_map();
    const auto u2 = [&](const std::size_t p) {
      const double ux = P.x[p] - A.l_r * x_ref_[p], uy = P.y[p] - A.l_r * y_ref_[p];
      const double uz = P.z[p] - (A.z_b + A.l_z * (z_ref_[p] - A.z_b0));
      return ux * ux + uy * uy + uz * uz;
    };
    // the two largest displacements u (squared) and the largest radius, each
    // thread over its share, then merged (maxima: exact in any order)
    struct Largest
    {
      double u1 = 0.0, u2 = 0.0, r_max = 0.0;
      bool   finite = true;
    };
    const Largest L = reduce_thread_shares(
      threads_, P.size(), Largest{},
      [&](const std::size_t begin, const std::size_t end) {
        Largest m;
        for (std::size_t p = begin; p < end; ++p)
          {
            const double u = u2(p);
            m.finite       = m.finite && u < INFINITY;
            if (u > m.u1)
              m.u2 = m.u1, m.u1 = u;
            else if (u > m.u2)
              m.u2 = u;
            m.r_max = std::max(m.r_max, P.r[p]);
          }
        return m;
      },
      [](const Largest &a, const Largest &b) {
        // the two largest of the four
        Largest m{std::max(a.u1, b.u1), std::max(std::min(a.u1, b.u1), std::max(a.u2, b.u2)),
                  std::max(a.r_max, b.r_max), a.finite && b.finite};
        return m;
      });
    if (!L.finite) // (a non-finite position: rebuilt, and the search reports it)
      return rebuild_neighbours();
    const double r_ref = L.r_max + dr; // (the largest radius at the build, bounded)
    const double a = std::sqrt(L.u1), b = std::sqrt(L.u2);
    if (a + b + 2.0 * dr + A.s * (2.0 * r_ref + skin) < skin && a + dr + A.s * (r_ref + skin) < skin)
      return;
    // The bounds fail. Where a few particles moved far and the rest little
    // (a loose particle rattling in its pore, in a packing at rest), those
    // few are re-anchored and their new neighbours listed. The few are those
    // with u >= 3 theta/4, theta the largest u that keeps both bounds: the
    // others stay below 3 theta/4, the re-anchored start again from u = 0, so
    // the next such update comes after a motion of at least theta/4, not at
    // the next particle that creeps past theta. Beyond 8 of them (each costs
    // a search over all particles and the list is merged anew) the lists are
    // rebuilt.
    const double theta = std::min(0.5 * (skin - 2.0 * dr - A.s * (2.0 * r_ref + skin)),
                                  skin - dr - A.s * (r_ref + skin));
    constexpr std::size_t most = 8;
    if (theta > 0.0)
      {
        const double               low2 = 0.5625 * theta * theta; // (3 theta/4)^2
        std::vector<std::uint32_t> fast;
        for (std::size_t p = 0; p < P.size() && fast.size() <= most; ++p)
          if (!(u2(p) < low2))
            fast.push_back(std::uint32_t(p));
        if (fast.size() <= most)
          return extend_neighbours(fast, A, dr);
      }
    rebuild_neighbours();
  }

  void DemSystem::step(const double dt)
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw std::invalid_argument("DemSystem::step: time step " + std::to_string(dt) +
                                  " s must be positive and finite");
    update_neighbour_lists();
    // One thread: each contact adds its force to its two particles as it is
    // computed. Several threads: each contact stores its force, and each
    // thread adds those of its range of the list afterwards (integrate()).
    // Both sum a particle's contacts in increasing contact order and then
    // the walls, so the two paths give bitwise the same forces.
    // With the contact kernel (pair_kernel.cc), in the cold state every
    // contact is computed on vector lanes (one thread adds the forces to
    // the particles after, in contact order; several store them); in the
    // sintering state the bonds are, and the general loop takes the rest
    // (the contacts that are not bonds, bonds breaking now), both storing
    // per-contact forces. Every path sums a particle's contacts in the same
    // fixed order.
    const bool sinter = maxwell_ && !pairs_.maxwell.empty();
    kernel_pass_      = pair_kernel_applies(sinter);
    const bool one    = threads_ == 1;
    split_contacts(); // (the threads' ranges of the list; one thread: the whole list)
    if (one)          // (the particles' sums start from zero)
      {
        ParticleStore &Pp = particles_;
        for (auto *v : {&Pp.fx, &Pp.fy, &Pp.fz, &Pp.tx, &Pp.ty, &Pp.tz})
          std::fill(v->begin(), v->end(), 0.0);
      }
    if (kernel_pass_ && !sinter)
      compute_cold_kernel(dt, one); // (every contact; the walls in its region)
    else if (kernel_pass_)
      {
        compute_pair_kernel(dt); // (the bonds; the walls in its region)
        compute_pair_forces<true, false>(dt); // (the rest)
        if (one) // added in contact order (several threads: integrate())
          scatter_pair_forces();
      }
    else
      {
        if (one)
          sinter ? compute_pair_forces<true, true>(dt) : compute_pair_forces<false, true>(dt);
        else
          sinter ? compute_pair_forces<true, false>(dt) : compute_pair_forces<false, false>(dt);
        compute_wall_forces(dt);
      }
    if (one)
      add_wall_forces(0, particles_.size());
    // (several threads: added by each thread to the particles it then moves)
    // (the contact kernels' regions zero the sums with several threads)
    integrate(dt, one ? ForceSource::summed : kernel_pass_ && !sinter ? ForceSource::touching : ForceSource::contacts,
              kernel_pass_);
    if (sinter && diffusion_active_ && parameters_.sintering.mass_conservation &&
        counters_.steps % parameters_.sintering.mass_conservation_interval == 0)
      conserve_mass(); // radii grow for the lens volumes the flow made (docs/model.md §4)

    sum_wall_reactions();
    walls_.advance(dt); // the punch faces move by their prescribed velocities
    time_ += dt;
    ++counters_.steps;
  }

  double DemSystem::period_factor(const std::size_t p, const double period_radius) const
  {
    if (!(period_radius > 0.0))
      return 1.0;
    const double q = period_radius / particles_.r0[p];
    return std::max(1.0, q * q);
  }

  void DemSystem::set_mass_scaling(const double beta)
  {
    if (!(beta >= 1.0) || !std::isfinite(beta))
      throw std::invalid_argument("DemSystem::set_mass_scaling: beta = " + std::to_string(beta) +
                                  " must be >= 1 and finite");
    if (beta != mass_scaling_)
      set_masses(beta, period_radius_);
  }

  void DemSystem::set_equal_period(const bool on)
  {
    if (on != equal_period())
      set_masses(mass_scaling_, on ? median_r0_ : 0.0);
  }

  void DemSystem::set_masses(const double beta, const double period_radius)
  {
    ParticleStore &P = particles_;
    // heavier: momenta kept (v' = v m_old / m_new); lighter: velocities
    // kept. Either way the switch never adds kinetic energy. (With the
    // equal-period factor unchanged its ratio is exactly 1.)
    const double b = std::min(1.0, mass_scaling_ / beta);
    for (std::size_t p = 0; p < P.size(); ++p)
      {
        const double f_old = period_factor(p, period_radius_), f_new = period_factor(p, period_radius);
        const double k     = f_old == f_new ? b : std::min(1.0, (mass_scaling_ * f_old) / (beta * f_new));
        P.set_scaled_inertia(p, beta, f_new);
        P.vx[p] *= k, P.vy[p] *= k, P.vz[p] *= k;
        P.wx[p] *= k, P.wy[p] *= k, P.wz[p] *= k;
      }
    for (std::size_t c = 0; c < pairs_.i.size(); ++c)
      pairs_.m_star[c] = P.pair_effective_mass(pairs_.i[c], pairs_.j[c]);
    max_inv_mass_ = *std::max_element(P.inv_mass.begin(), P.inv_mass.end());
    mass_scaling_ = beta, period_radius_ = period_radius;
  }

  WallReactions DemSystem::reactions_at_rest()
  {
    const State saved = save_state();
    step(1e-300 * std::max(1.0, time_)); // forces of the state, motion below round-off
    const WallReactions r = reactions_;
    restore_state(saved);
    return r;
  }

  double DemSystem::max_speed() const
  {
    const ParticleStore &P  = particles_;
    double               v2 = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
      v2 = std::max(v2, P.vx[p] * P.vx[p] + P.vy[p] * P.vy[p] + P.vz[p] * P.vz[p]);
    return std::sqrt(v2);
  }

  void DemSystem::apply_axial_strain(const double z0, const double strain)
  {
    ParticleStore &P     = particles_;
    double         shift = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
      {
        const double dz = strain * (P.z[p] - z0);
        P.z[p] += dz;
        shift = std::max(shift, std::fabs(dz));
      }
    // keep the rebuild criterion conservative
    const double d = std::sqrt(max_disp2_) + shift;
    max_disp2_     = d * d;
  }
  bool engine_contracts_fma()
  {
#ifdef __FMA__
    return true;
#else
    return false;
#endif
  }
} // namespace hotpress::dem
