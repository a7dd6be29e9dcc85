#include "dem/engine/dem_system.h"

#include <tuple>

#include "dem/contact/hertz_normal.h"
#include "dem/contact/normal_damping.h"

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

    /// Rotates a history vector into the plane normal to n, keeping its length.
    inline void rotate_into_plane(double &sx, double &sy, double &sz, const double nx,
                                  const double ny, const double nz)
    {
      const double sn   = sx * nx + sy * ny + sz * nz;
      const double len2 = sx * sx + sy * sy + sz * sz;
      const double px = sx - sn * nx, py = sy - sn * ny, pz = sz - sn * nz;
      const double plen2 = px * px + py * py + pz * pz;
      const double k     = plen2 > 0.0 ? std::sqrt(len2 / plen2) : 0.0;
      sx = px * k, sy = py * k, sz = pz * k;
    }
  } // namespace

  DemSystem::DemSystem(const Specimen &specimen, const material::PowderMaterial &material,
                       const DemParameters &parameters)
    : material_(material), parameters_(parameters),
      pair_friction_(parameters.contact.friction, parameters.contact.tangential_damping_ratio),
      wall_friction_{{CoulombFriction(parameters.die_wall.friction,
                                      parameters.contact.tangential_damping_ratio),
                      CoulombFriction(parameters.punch.friction,
                                      parameters.contact.tangential_damping_ratio),
                      CoulombFriction(parameters.punch.friction,
                                      parameters.contact.tangential_damping_ratio)}}
  {
    material_.validate();
    check_parameters(parameters_);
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
    max_inv_mass_ = *std::max_element(particles_.inv_mass.begin(), particles_.inv_mass.end());

    if (specimen.die_radius > 0.0)
      {
        walls_.radius   = specimen.die_radius;
        walls_.z_bottom = specimen.bottom_z;
        walls_.z_top    = specimen.top_z;
      }
    else
      walls_.present = {{false, false, false}};

    threads_ = parameters_.integration.threads > 0 ? parameters_.integration.threads
                                                   : omp_get_max_threads();
    if (parameters_.sintering.enabled)
      maxwell_ = std::make_unique<MaxwellSintering>(MaxwellSinteringParameters{
        material_.surface_energy, material_.dihedral_angle, material_.bond_strength,
        parameters_.contact.damping_ratio});
    temperature_ = -1.0; // force the first update
    set_temperature(material_.reference_temperature);
  }

  DemSystem::~DemSystem() = default;

  void DemSystem::set_mass_scaling(const double beta)
  {
    parameters_.integration.mass_scaling = beta;
    particles_.set_mass_scaling(beta);
    max_inv_mass_ = *std::max_element(particles_.inv_mass.begin(), particles_.inv_mass.end());
    must_rebuild_ = true; // pair effective masses are list constants
  }

  void DemSystem::set_friction_override(const bool frictionless)
  {
    const auto &c = parameters_.contact;
    pair_friction_ = CoulombFriction(frictionless ? 0.0 : c.friction, c.tangential_damping_ratio);
    wall_friction_[die_wall] = CoulombFriction(frictionless ? 0.0 : parameters_.die_wall.friction,
                                               c.tangential_damping_ratio);
    for (const unsigned w : {bottom_punch, top_punch})
      wall_friction_[w] = CoulombFriction(frictionless ? 0.0 : parameters_.punch.friction,
                                          c.tangential_damping_ratio);
  }

  void DemSystem::set_temperature(const double T)
  {
    if (T == temperature_)
      return;
    if (!(T > 0.0) || !std::isfinite(T))
      throw std::invalid_argument("DemSystem: temperature " + std::to_string(T) +
                                  " K must be positive and finite");
    temperature_ = T;
    // thermal expansion, always from the reference radius (MODEL.md 3)
    const double s = material_.radius_scale(T);
    if (s != radius_scale_ || particles_.r[0] != particles_.r0[0] * s)
      {
        radius_scale_ = s;
        sqrt_scale_   = std::sqrt(s);
        for (std::size_t p = 0; p < particles_.size(); ++p)
          particles_.r[p] = particles_.r0[p] * s;
      }
    const double E = material_.E(T), nu = material_.nu(T), G = material_.G(T);
    const double f = modulus_scale_;
    E_star_pp_     = f * effective_modulus(E, nu, E, nu);
    G_star_pp_     = f * effective_shear_modulus(G, nu, G, nu);
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallMaterial &m = w == die_wall ? parameters_.die_wall : parameters_.punch;
        E_star_w_[w]          = f * effective_modulus(E, nu, m.youngs_modulus, m.poisson_ratio);
        G_star_w_[w] = f * effective_shear_modulus(G, nu, m.shear_modulus(), m.poisson_ratio);
      }
    D_eff_            = material_.effective_diffusivity(T);
    diffusion_active_ = maxwell_ && T >= material_.activation_temperature;
    // the sintering state is built the first time it can be needed
    if (diffusion_active_ && pairs_.maxwell.size() != pairs_.size())
      pairs_.maxwell.resize(pairs_.size());
  }

  bool DemSystem::needs_rebuild() const
  {
    if (must_rebuild_)
      return true;
    const double skin  = parameters_.integration.skin;
    const double dr    = max_r0_ * std::fabs(radius_scale_ - scale_ref_);
    const double dmax  = std::sqrt(max_disp2_);
    if (2.0 * (dmax + dr) > skin) // two particles approaching each other
      return true;
    const double dwall = std::max({std::fabs(walls_.radius - walls_ref_.radius),
                                   std::fabs(walls_.z_bottom - walls_ref_.z_bottom),
                                   std::fabs(walls_.z_top - walls_ref_.z_top)});
    return dmax + dr + dwall > skin;
  }

  void DemSystem::step(const double dt)
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw std::invalid_argument("DemSystem::step: time step " + std::to_string(dt) +
                                  " s must be positive and finite");
    if (needs_rebuild())
      rebuild_neighbours();
    // One thread: each contact adds its force to its two particles as it is
    // computed. Several threads: each contact stores its force and every
    // particle gathers its contacts afterwards. Both sum a particle's
    // contacts in increasing contact order and then the walls, so the two
    // paths give bitwise the same forces.
    const bool scatter = threads_ == 1;
    const bool sinter  = maxwell_ && !pairs_.maxwell.empty();
    if (scatter)
      {
        ParticleStore &Pp = particles_;
        for (auto *v : {&Pp.fx, &Pp.fy, &Pp.fz, &Pp.tx, &Pp.ty, &Pp.tz})
          std::fill(v->begin(), v->end(), 0.0);
        sinter ? compute_pair_forces<true, true>(dt) : compute_pair_forces<false, true>(dt);
        compute_wall_forces(dt);
        add_wall_forces();
      }
    else
      {
        sinter ? compute_pair_forces<true, false>(dt) : compute_pair_forces<false, false>(dt);
        compute_wall_forces(dt);
        gather_forces();
      }
    integrate(dt);

    // wall reactions, summed serially in a fixed order
    reactions_ = WallReactions{};
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &c = wall_[w];
        for (std::size_t k = 0; k < c.size(); ++k)
          if (c.fn[k] != 0.0 || c.kn[k] != 0.0)
            {
              reactions_.normal_force[w] += c.fn[k];
              reactions_.stiffness[w] += c.kn[k];
              reactions_.contacts[w] += c.kn[k] > 0.0 ? 1u : 0u;
              if (w == die_wall)
                reactions_.die_axial_friction += c.ft_axial[k];
            }
      }
    time_ += dt;
    ++counters_.steps;
  }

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
    const double xi     = parameters_.contact.damping_ratio;
    const bool   mindlin = parameters_.contact.tangential_stiffness == TangentialStiffness::mindlin;
    const double kt_ratio   = parameters_.contact.tangential_ratio;
    const bool   flowing    = diffusion_active_;
    const double D_eff      = D_eff_;
    const double visc_t     = parameters_.sintering.tangential_viscosity_fraction;
    const CoulombFriction friction = pair_friction_;
    const MaxwellSintering *maxwell = maxwell_.get();
    std::uint64_t formed = 0, broken_count = 0;

#pragma omp parallel for schedule(static) num_threads(threads_) reduction(+ : formed, broken_count) if (!Scatter)
    for (std::size_t k = 0; k < n_pairs; ++k)
      {
        const std::uint32_t i = P.i[k], j = P.j[k];
        const double dx = X[j] - X[i], dy = Y[j] - Y[i], dz = Z[j] - Z[i];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double ri = R[i], rj = R[j], rsum = ri + rj;
        std::uint8_t flags = P.flags[k];
        const bool   was_bonded = Sintering && (flags & PairContacts::bonded);
        if (!was_bonded && d2 >= rsum * rsum)
          {
            // out of contact: history is forgotten (a new contact starts afresh)
            if (flags)
              {
                P.flags[k] = 0;
                P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                if constexpr (Sintering)
                  P.maxwell[k] = MaxwellState{};
              }
            if constexpr (!Scatter)
              {
                P.fx[k] = P.fy[k] = P.fz[k] = 0.0;
                P.cx[k] = P.cy[k] = P.cz[k] = 0.0;
              }
            P.fn[k] = 0.0;
            continue;
          }
        const double d = std::sqrt(d2), inv_d = 1.0 / d;
        const double nx = dx * inv_d, ny = dy * inv_d, nz = dz * inv_d; // from i to j
        const double delta = rsum - d;                                  // overlap
        // lever arms to the radical plane of the two spheres
        const double li = 0.5 * (d + (ri - rj) * rsum * inv_d);
        const double lj = d - li;
        // relative velocity of i w.r.t. j at the contact point:
        // v_i - v_j + (l_i w_i + l_j w_j) x n
        const double ax = li * WX[i] + lj * WX[j], ay = li * WY[i] + lj * WY[j],
                     az = li * WZ[i] + lj * WZ[j];
        const double vrx = VX[i] - VX[j] + (ay * nz - az * ny);
        const double vry = VY[i] - VY[j] + (az * nx - ax * nz);
        const double vrz = VZ[i] - VZ[j] + (ax * ny - ay * nx);
        const double vn  = vrx * nx + vry * ny + vrz * nz; // d(delta)/dt, + approaching
        const Vec3d  vt{vrx - vn * nx, vry - vn * ny, vrz - vn * nz};
        const Vec3d  n{nx, ny, nz};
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
              delta_kv = delta - P.maxwell[k].delta_v * s;
            if (!bonded && flowing && delta_kv > 0.0)
              {
                // KV -> Maxwell: bond with the spring at the current Hertz force
                const MaxwellState &old = P.maxwell[k];
                P.maxwell[k] = MaxwellSintering::bond(sqrt_R * sqrt_R, delta, s,
                                                      broken ? old.delta_v : 0.0,
                                                      broken ? old.neck : 0.0);
                P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                bonded = true, broken = false;
                ++formed;
              }
            if (bonded)
              {
                MaxwellState &st  = P.maxwell[k];
                const double  rbar = 2.0 * sqrt_R * sqrt_R; // 2 r_i r_j/(r_i + r_j)
                const auto res = maxwell->step(st, delta, vn, dt, E_star, sqrt_R, rbar, m_star,
                                               D_eff, flowing, s);
                Fn = res.normal_force;
                if (maxwell->breaks(st, res, flowing, s))
                  {
                    // the bond breaks: Kelvin-Voigt about the kept viscous offset
                    bonded = false, broken = true;
                    ++broken_count;
                    P.sx[k] = P.sy[k] = P.sz[k] = 0.0;
                    delta_kv = delta - st.delta_v * s;
                  }
                else if (visc_t > 0.0 && flowing && !st.capped)
                  {
                    // optional tangential Maxwell element (force history in s)
                    double Fx = P.sx[k], Fy = P.sy[k], Fz = P.sz[k];
                    rotate_into_plane(Fx, Fy, Fz, nx, ny, nz);
                    const double eta_t = visc_t * MaxwellSintering::viscosity(st.neck * s, D_eff);
                    const double kt    = kt_ratio * res.stiffness;
                    const double h     = eta_t > 0.0 ? kt * dt / eta_t : INFINITY;
                    const double e     = std::exp(-h);
                    Ft = {Fx * e - eta_t * vt.x * (1.0 - e), Fy * e - eta_t * vt.y * (1.0 - e),
                          Fz * e - eta_t * vt.z * (1.0 - e)};
                    P.sx[k] = Ft.x, P.sy[k] = Ft.y, P.sz[k] = Ft.z;
                  }
              }
          }
        if (!bonded)
          {
            if (delta_kv > 0.0)
              {
                // Kelvin-Voigt: Hertz + viscous damping, no tension (MODEL.md 3)
                const double a_H = sqrt_R * std::sqrt(delta_kv);                  // sqrt(R* delta)
                const double k_n = HertzNormal::stiffness_from_radius(E_star, a_H); // 2 E* a_H
                const double Fe  = HertzNormal::force_from_stiffness(k_n, delta_kv); // (2/3) k_n delta
                const double c_n = 2.0 * xi * std::sqrt(m_star * k_n);            // NormalDamping
                Fn               = std::max(Fe + c_n * vn, 0.0);
                const double k_t = mindlin ? CoulombFriction::mindlin_stiffness(G_star, a_H)
                                           : kt_ratio * k_n;
                Vec3d spring{P.sx[k], P.sy[k], P.sz[k]};
                bool  sliding;
                Ft = friction.update(spring, n, vt, dt, k_t, m_star, Fn, sliding);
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
    counters_.bonds_formed += formed;
    counters_.bonds_broken += broken_count;
  }

  void DemSystem::compute_wall_forces(const double dt)
  {
    const double xi = parameters_.contact.damping_ratio;
    const bool   mindlin = parameters_.contact.tangential_stiffness == TangentialStiffness::mindlin;
    const double kt_ratio = parameters_.contact.tangential_ratio;
    const ParticleStore &Pp = particles_;
    for (unsigned w = 0; w < n_walls; ++w)
      {
        WallContacts &C = wall_[w];
        if (!walls_.present[w] || C.size() == 0)
          continue;
        const double E_star = E_star_w_[w], G_star = G_star_w_[w];
        const CoulombFriction friction = wall_friction_[w];
        const DieWalls        W        = walls_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
        for (std::size_t k = 0; k < C.size(); ++k)
          {
            const std::uint32_t p = C.p[k];
            const double        r = Pp.r[p];
            double nx = 0, ny = 0, nz = 0, delta = 0, vwx = 0, vwy = 0, vwz = 0;
            if (w == die_wall)
              {
                const double rho = std::sqrt(Pp.x[p] * Pp.x[p] + Pp.y[p] * Pp.y[p]);
                delta            = rho + r - W.radius;
                if (rho > 0.0)
                  nx = Pp.x[p] / rho, ny = Pp.y[p] / rho;
                else
                  nx = 1.0;
                vwx = W.radius_rate * nx, vwy = W.radius_rate * ny;
              }
            else if (w == bottom_punch)
              {
                delta = W.z_bottom - (Pp.z[p] - r);
                nz    = -1.0;
                vwz   = W.v_bottom;
              }
            else
              {
                delta = Pp.z[p] + r - W.z_top;
                nz    = 1.0;
                vwz   = W.v_top;
              }
            if (!(delta > 0.0))
              {
                C.touching[k] = 0;
                C.sx[k] = C.sy[k] = C.sz[k] = 0.0;
                C.fx[k] = C.fy[k] = C.fz[k] = C.tx[k] = C.ty[k] = C.tz[k] = 0.0;
                C.fn[k] = C.kn[k] = C.ft_axial[k] = 0.0;
                continue;
              }
            // the wall is partner j with infinite radius and mass: R* = r, m* = m
            const double l  = r - delta; // lever arm to the wall surface
            const double ax = l * Pp.wx[p], ay = l * Pp.wy[p], az = l * Pp.wz[p];
            const double vrx = Pp.vx[p] - vwx + (ay * nz - az * ny);
            const double vry = Pp.vy[p] - vwy + (az * nx - ax * nz);
            const double vrz = Pp.vz[p] - vwz + (ax * ny - ay * nx);
            const double vn  = vrx * nx + vry * ny + vrz * nz;
            const Vec3d  vt{vrx - vn * nx, vry - vn * ny, vrz - vn * nz};
            const double m_star = 1.0 / Pp.inv_mass[p];
            const double a_H    = std::sqrt(r * delta);
            const double k_n    = HertzNormal::stiffness_from_radius(E_star, a_H);
            const double Fe     = HertzNormal::force_from_stiffness(k_n, delta);
            const double c_n    = 2.0 * xi * std::sqrt(m_star * k_n);
            const double Fn     = std::max(Fe + c_n * vn, 0.0);
            const double k_t = mindlin ? CoulombFriction::mindlin_stiffness(G_star, a_H)
                                       : kt_ratio * k_n;
            Vec3d spring{C.sx[k], C.sy[k], C.sz[k]};
            bool  sliding;
            const Vec3d Ft = friction.update(spring, {nx, ny, nz}, vt, dt, k_t, m_star, Fn, sliding);
            C.sx[k] = spring.x, C.sy[k] = spring.y, C.sz[k] = spring.z;
            C.touching[k] = 1;
            C.fx[k]       = -Fn * nx + Ft.x;
            C.fy[k]       = -Fn * ny + Ft.y;
            C.fz[k]       = -Fn * nz + Ft.z;
            C.tx[k]       = l * (ny * Ft.z - nz * Ft.y);
            C.ty[k]       = l * (nz * Ft.x - nx * Ft.z);
            C.tz[k]       = l * (nx * Ft.y - ny * Ft.x);
            C.fn[k]       = Fn;
            C.kn[k]       = k_n;
            C.ft_axial[k] = Ft.z;
          }
      }
  }

  void DemSystem::add_wall_forces()
  {
    ParticleStore &Pp = particles_;
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &C = wall_[w];
        for (std::size_t k = 0; k < C.size(); ++k)
          {
            const std::uint32_t p = C.p[k];
            Pp.fx[p] += C.fx[k], Pp.fy[p] += C.fy[k], Pp.fz[p] += C.fz[k];
            Pp.tx[p] += C.tx[k], Pp.ty[p] += C.ty[k], Pp.tz[p] += C.tz[k];
          }
      }
  }

  void DemSystem::gather_forces()
  {
    ParticleStore      &Pp = particles_;
    const PairContacts &P  = pairs_;
    const std::size_t   n  = Pp.size();
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::size_t p = 0; p < n; ++p)
      {
        double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
        for (std::uint32_t e = incidence_start_[p]; e < incidence_start_[p + 1]; ++e)
          {
            const std::uint32_t code = incidence_[e];
            const std::uint32_t k    = code >> 1;
            if (code & 1u)
              {
                // p is j: force -f, torque l_j c
                Fx -= P.fx[k], Fy -= P.fy[k], Fz -= P.fz[k];
                Tx += P.lj[k] * P.cx[k], Ty += P.lj[k] * P.cy[k], Tz += P.lj[k] * P.cz[k];
              }
            else
              {
                Fx += P.fx[k], Fy += P.fy[k], Fz += P.fz[k];
                Tx += P.li[k] * P.cx[k], Ty += P.li[k] * P.cy[k], Tz += P.li[k] * P.cz[k];
              }
          }
        for (unsigned w = 0; w < n_walls; ++w)
          {
            const std::int32_t slot = wall_slot_[n_walls * p + w];
            if (slot >= 0)
              {
                const WallContacts &C = wall_[w];
                Fx += C.fx[slot], Fy += C.fy[slot], Fz += C.fz[slot];
                Tx += C.tx[slot], Ty += C.ty[slot], Tz += C.tz[slot];
              }
          }
        Pp.fx[p] = Fx, Pp.fy[p] = Fy, Pp.fz[p] = Fz;
        Pp.tx[p] = Tx, Pp.ty[p] = Ty, Pp.tz[p] = Tz;
      }
  }

  void DemSystem::integrate(const double dt)
  {
    ParticleStore &Pp = particles_;
    const std::size_t n = Pp.size();
    const double g = gravity_;
    const double tau_b = parameters_.integration.background_damping_time;
    const double decay = tau_b > 0.0 ? std::exp(-dt / tau_b) : 1.0; // background damping
    double max_d2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(max : max_d2) if (threads_ > 1)
    for (std::size_t p = 0; p < n; ++p)
      {
        const double im = Pp.inv_mass[p], iI = Pp.inv_inertia[p];
        // v(n+1/2) = v(n-1/2) + dt F/m;  x(n+1) = x(n) + dt v(n+1/2)
        Pp.vx[p] += dt * Pp.fx[p] * im;
        Pp.vy[p] += dt * Pp.fy[p] * im;
        Pp.vz[p] += dt * (Pp.fz[p] * im - g);
        Pp.wx[p] += dt * Pp.tx[p] * iI;
        Pp.wy[p] += dt * Pp.ty[p] * iI;
        Pp.wz[p] += dt * Pp.tz[p] * iI;
        if (decay < 1.0)
          {
            Pp.vx[p] *= decay, Pp.vy[p] *= decay, Pp.vz[p] *= decay;
            Pp.wx[p] *= decay, Pp.wy[p] *= decay, Pp.wz[p] *= decay;
          }
        Pp.x[p] += dt * Pp.vx[p];
        Pp.y[p] += dt * Pp.vy[p];
        Pp.z[p] += dt * Pp.vz[p];
        const double ddx = Pp.x[p] - x_ref_[p], ddy = Pp.y[p] - y_ref_[p], ddz = Pp.z[p] - z_ref_[p];
        max_d2 = std::max(max_d2, ddx * ddx + ddy * ddy + ddz * ddz);
      }
    max_disp2_ = max_d2;
  }

  // The evolving members and the State fields, in the same order: one list
  // each, so that saving and restoring cannot drift apart.
  // The evolving members, in the order of State::tie(): saving and restoring
  // (and checkpoints, through State::tie) use one list each side.
  auto DemSystem::state_members()
  {
    return std::tie(particles_, pairs_, wall_, incidence_start_, incidence_, wall_slot_,
                    reactions_, counters_, walls_, walls_ref_, x_ref_, y_ref_, z_ref_, scale_ref_,
                    max_disp2_, must_rebuild_, time_, gravity_, modulus_scale_,
                    parameters_.integration.background_damping_time, temperature_);
  }

  DemSystem::State DemSystem::save_state() const
  {
    State s;
    s.tie() = const_cast<DemSystem *>(this)->state_members(); // copies only
    return s;
  }

  void DemSystem::restore_state(const State &s)
  {
    if (s.particles.size() != particles_.size())
      throw std::invalid_argument("DemSystem::restore_state: the state has " +
                                  std::to_string(s.particles.size()) + " particles, the system " +
                                  std::to_string(particles_.size()));
    state_members() = const_cast<State &>(s).tie(); // copies only
    // the temperature-dependent constants follow from the temperature; the
    // radii are recomputed from r0 by the same formula, so they are bitwise
    // those that were saved
    const double T = temperature_;
    temperature_   = -1.0;
    set_temperature(T);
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

  double DemSystem::stable_time_step() const
  {
    // For each contact: the normal mode k_n/m* and the tangential-rotational
    // mode k_t (1/m* + l_i^2/I_i + l_j^2/I_j); dt = C / sqrt(max omega^2).
    const ParticleStore &Pp = particles_;
    const PairContacts  &P  = pairs_;
    const bool   mindlin = parameters_.contact.tangential_stiffness == TangentialStiffness::mindlin;
    const double kt_ratio = parameters_.contact.tangential_ratio;
    double       w2max    = 0.0;
    for (std::size_t k = 0; k < P.size(); ++k)
      {
        const std::uint32_t i = P.i[k], j = P.j[k];
        const double dx = Pp.x[j] - Pp.x[i], dy = Pp.y[j] - Pp.y[i], dz = Pp.z[j] - Pp.z[i];
        const double d  = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double delta = Pp.r[i] + Pp.r[j] - d;
        const bool   bonded = (P.flags[k] & PairContacts::bonded) && !P.maxwell.empty();
        const bool   broken = (P.flags[k] & PairContacts::broken) && !P.maxwell.empty();
        const double d_kv   = broken ? delta - P.maxwell[k].delta_v * radius_scale_ : delta;
        if (!(d_kv > 0.0) && !bonded)
          continue;
        const double sqrt_R = P.sqrt_R0[k] * sqrt_scale_;
        double       k_n, k_t;
        if (bonded)
          {
            k_n = MaxwellSintering::spring_stiffness(E_star_pp_, sqrt_R, P.maxwell[k].delta_e);
            k_t = parameters_.sintering.tangential_viscosity_fraction > 0.0 ? kt_ratio * k_n : 0.0;
          }
        else
          {
            const double a_H = sqrt_R * std::sqrt(d_kv);
            k_n = 2.0 * E_star_pp_ * a_H;
            k_t = mindlin ? 8.0 * G_star_pp_ * a_H : kt_ratio * k_n;
          }
        const double inv_m = Pp.inv_mass[i] + Pp.inv_mass[j]; // 1/m*
        const double li = Pp.r[i], lj = Pp.r[j];
        const double rot = inv_m + li * li * Pp.inv_inertia[i] + lj * lj * Pp.inv_inertia[j];
        w2max = std::max({w2max, k_n * inv_m, k_t * rot});
      }
    for (unsigned w = 0; w < n_walls; ++w)
      {
        const WallContacts &C = wall_[w];
        for (std::size_t k = 0; k < C.size(); ++k)
          if (C.kn[k] > 0.0)
            {
              const std::uint32_t p = C.p[k];
              const double k_t = mindlin ? C.kn[k] * 4.0 * G_star_w_[w] / E_star_w_[w]
                                         : kt_ratio * C.kn[k];
              const double r = Pp.r[p];
              w2max = std::max({w2max, C.kn[k] * Pp.inv_mass[p],
                                k_t * (Pp.inv_mass[p] + r * r * Pp.inv_inertia[p])});
            }
      }
    // floor: a contact at the reference overlap between the two smallest
    // particles, so that free flight (generation) still resolves impacts
    {
      const double r_min  = min_r0_ * radius_scale_;
      const double R_star = 0.5 * r_min;
      const double a_H    = std::sqrt(R_star * parameters_.integration.reference_overlap * r_min);
      const double k_n    = 2.0 * E_star_pp_ * a_H;
      const double inv_m  = 2.0 * max_inv_mass_;
      w2max = std::max(w2max, k_n * inv_m * 3.5);
    }
    const double cap = parameters_.integration.max_time_step;
    return std::min(cap, parameters_.integration.safety_factor / std::sqrt(w2max));
  }
} // namespace hotpress::dem
