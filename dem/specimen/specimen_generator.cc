#include "dem/specimen/specimen_generator.h"

#include "common/stop_signals.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/engine/pressure_servo.h"
#include "dem/specimen/random.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hotpress::dem
{
  namespace
  {
    void check(const GeneratorParameters &g)
    {
      auto need = [](bool ok, const std::string &msg) {
        if (!ok)
          throw std::invalid_argument("specimen generator: " + msg);
      };
      need(g.particles >= 1 && g.particles <= 5000000,
           "number of particles " + std::to_string(g.particles) + " must be in [1, 5e6]");
      need(g.die_radius > 0.0, "die radius must be > 0");
      need(g.cloud_density > 0.0 && g.cloud_density <= 0.4,
           "cloud density " + std::to_string(g.cloud_density) + " must be in (0, 0.4]");
      need(g.pouring_friction >= 0.0, "pouring friction must be >= 0");
      need(g.tamping_stress > 0.0, "tamping stress must be > 0");
      need(g.poured_density > g.cloud_density && g.poured_density < 0.8,
           "poured density " + std::to_string(g.poured_density) +
             " must exceed the cloud density and be < 0.8");
      need(g.settling_stress > 0.0, "settling stress must be > 0");
      need(g.contraction_rate > 0.0, "contraction rate must be > 0");
      need(g.rest_energy_ratio > 0.0, "rest energy ratio must be > 0");
    }
  } // namespace

  namespace
  {
    /// SIGINT/SIGTERM (common/stop_signals.h) end the generation: nothing of
    /// it is kept (a packing half made is no specimen).
    void stop_if_asked(const std::string &phase, const double t)
    {
      if (stop_requested())
        throw Interrupted("the specimen generation was stopped by " + stop_signal_name() + " while " + phase +
                          " (after " + std::to_string(t) + " s of simulated time)");
    }
  } // namespace

  Specimen loose_cloud(const GeneratorParameters &g, const SizeDistribution &sizes)
  {
    check(g);
    Random              rng(g.seed);
    std::vector<double> d = sample_diameters(sizes, g.particles, rng);
    if (d.front() >= 2.0 * g.die_radius || sizes.d_max() >= 2.0 * g.die_radius)
      throw std::invalid_argument("specimen generator: the largest diameter must be smaller "
                                  "than the die diameter");
    std::sort(d.begin(), d.end(), std::greater<>());
    double V_solid = 0.0;
    for (const double v : d)
      V_solid += M_PI / 6.0 * v * v * v;
    const double R = g.die_radius;
    const double H = V_solid / (g.cloud_density * M_PI * R * R);

    // insertion grid: cells of the mean diameter; a candidate checks the
    // cells within its radius + the largest radius
    double dmean = 0.0;
    for (const double v : d)
      dmean += v / double(d.size());
    const double h  = std::max(dmean, 1e-9);
    const int    nc = int(std::ceil(2 * R / h)) + 1, nz = int(std::ceil(H / h)) + 1;
    std::vector<std::vector<std::uint32_t>> cells(std::size_t(nc) * nc * nz);
    auto cell = [&](double x, double y, double z) {
      const int cx = std::clamp(int((x + R) / h), 0, nc - 1);
      const int cy = std::clamp(int((y + R) / h), 0, nc - 1);
      const int cz = std::clamp(int(z / h), 0, nz - 1);
      return std::array<int, 3>{cx, cy, cz};
    };
    Specimen s;
    s.die_radius = R, s.bottom_z = 0.0, s.top_z = H;
    const double r_max = 0.5 * d.front();
    for (const double dk : d)
      {
        stop_if_asked("placing the loose cloud", 0.0);
        const double r = 0.5 * dk;
        bool         placed = false;
        for (int attempt = 0; attempt < 20000 && !placed; ++attempt)
          {
            // uniform in the disc of radius R - r and in height
            const double rho = (R - r) * std::sqrt(rng.uniform());
            const double phi = 2.0 * M_PI * rng.uniform();
            const double x = rho * std::cos(phi), y = rho * std::sin(phi);
            const double z = r + (H - 2 * r) * rng.uniform();
            const auto   c = cell(x, y, z);
            const int    m = int(std::ceil((r + r_max) / h));
            bool         free = true;
            for (int kz = std::max(0, c[2] - m); free && kz <= std::min(nz - 1, c[2] + m); ++kz)
              for (int ky = std::max(0, c[1] - m); free && ky <= std::min(nc - 1, c[1] + m); ++ky)
                for (int kx = std::max(0, c[0] - m); free && kx <= std::min(nc - 1, c[0] + m); ++kx)
                  for (const std::uint32_t q : cells[(std::size_t(kz) * nc + ky) * nc + kx])
                    {
                      const double dx = s.x[q] - x, dy = s.y[q] - y, dz = s.z[q] - z;
                      const double cut = s.radius[q] + r;
                      if (dx * dx + dy * dy + dz * dz < cut * cut)
                        {
                          free = false;
                          break;
                        }
                    }
            if (free)
              {
                cells[(std::size_t(c[2]) * nc + c[1]) * nc + c[0]].push_back(
                  std::uint32_t(s.size()));
                s.x.push_back(x), s.y.push_back(y), s.z.push_back(z), s.radius.push_back(r);
                placed = true;
              }
          }
        if (!placed)
          throw std::runtime_error("specimen generator: could not place particle " +
                                   std::to_string(s.size() + 1) + " of " +
                                   std::to_string(g.particles) +
                                   " in the loose cloud; lower the cloud density");
      }
    return s;
  }

  Specimen generate_specimen(const GeneratorParameters &g, const SizeDistribution &sizes,
                             const material::PowderMaterial &material, const DemParameters &dem,
                             GeneratorReport *report, const GeneratorProgress &progress)
  {
    Specimen cloud = loose_cloud(g, sizes);
    const double R  = g.die_radius, H0 = cloud.top_z;

    DemParameters p = dem;
    p.sintering.enabled         = false;
    p.contact.friction          = g.pouring_friction;
    p.die_wall.friction         = g.pouring_friction;
    p.punch.friction            = g.pouring_friction;
    p.integration.floor_coordination = INFINITY; // free flight: the time-step floor always applies
    // the settling force acts on the scaled masses: the equal-period factor of
    // a process run's frozen stages ('below activation') would change the
    // pouring, so only 'on' applies here
    if (p.integration.equal_period_mass_scaling == IntegrationParameters::EqualPeriod::frozen)
      p.integration.equal_period_mass_scaling = IntegrationParameters::EqualPeriod::off;
    DemSystem s(cloud, material, p);
    // body force giving the settling stress at the bottom of a packing at
    // the expected poured density ~0.65 (acts on scaled masses)
    const double rho_scaled = material.theoretical_density * p.integration.mass_scaling;
    const double H_pack     = H0 * g.cloud_density / 0.65;
    s.set_gravity(g.settling_stress / (rho_scaled * 0.65 * H_pack));

    const double r_min = *std::min_element(cloud.radius.begin(), cloud.radius.end());
    double       dt    = s.stable_time_step();
    std::size_t  steps = 0;
    auto time_step = [&]() {
      if (steps % p.integration.time_step_interval == 0)
        dt = s.stable_time_step();
      // no tunnelling: a particle moves at most a small fraction of the
      // smallest radius per step
      return std::min(dt, 0.02 * r_min / std::max(s.max_speed(), 1e-300));
    };

    // (b) contraction: the lid descends to the fill height of the poured
    // density and the cloud is contracted with it (the homogeneous part of
    // the boundary motion, affine in z), so every particle takes part, not
    // only those at a compaction front. Frictionless, so the particles can
    // slide into place. The rate slows down as force chains reach the lid
    // (an imposed fast rate would load the first chains to hundreds of MPa,
    // since the mass-scaled particles rearrange slowly).
    const double A        = M_PI * R * R;
    const double V_solid  = cloud.solid_volume();
    const double H_target = V_solid / (g.poured_density * A);
    double       t_local  = 0.0;
    double       h_step   = dt;
    double       sigma_f  = 0.0; // lid stress, low-pass filtered over ~2 s
    s.set_background_damping(g.settling_damping_time);
    s.set_friction_override(true);
    while (s.walls().z_top - s.walls().z_bottom > H_target)
      {
        if (steps % 20 == 0)
          h_step = time_step();
        const double H = s.walls().z_top - s.walls().z_bottom;
        sigma_f += (1.0 - std::exp(-h_step / 2.0)) *
                   (s.reactions().normal_force[top_punch] / A - sigma_f);
        const double slow = std::clamp(1.0 - sigma_f / g.tamping_stress, 0.01, 1.0);
        const double dz   = std::min(g.contraction_rate * slow * H * h_step, H - H_target);
        // the lid moves with the affine field, so relative to the particles
        // next to it (whose velocities exclude the affine part) it is at rest
        s.walls().v_top = 0.0;
        s.step(h_step);
        s.apply_axial_strain(s.walls().z_bottom, -dz / H);
        s.walls().z_top -= dz;
        t_local += h_step, ++steps;
        if (progress && steps % 2000 == 0)
          progress("contraction", std::min(1.0, (H0 - H) / (H0 - H_target)));
        if (steps % 50 == 0)
          stop_if_asked("contracting", t_local);
        if (t_local > g.max_time)
          throw std::runtime_error("specimen generator: the contraction did not finish within "
                                   "the maximum time; raise the contraction rate");
      }
    // (b') friction on, the packing comes to rest under the body force with
    // the lid at the fill height
    s.set_friction_override(false);
    {
      std::size_t calm = 0;
      while (calm < 3)
        {
          if (steps % 20 == 0)
            h_step = time_step();
          s.step(h_step);
          t_local += h_step, ++steps;
          if (steps % 50 == 0)
            stop_if_asked("coming to rest", t_local);
          if (steps % 200 == 0)
            {
              const Measurements mm = measure(s);
              calm = mm.energy_ratio < g.rest_energy_ratio ? calm + 1 : 0;
              if (progress && steps % 2000 == 0)
                progress("resting", std::min(1.0, g.rest_energy_ratio / std::max(mm.energy_ratio, 1e-300)));
            }
          if (t_local > g.max_time)
            throw std::runtime_error("specimen generator: the packing did not come to rest");
        }
    }
    // (c) lift the lid and let the packing come to rest under the body force
    s.walls().v_top  = 0.0;
    s.walls().z_top  = H0 * 2.0;
    s.walls().present[top_punch] = false;
    s.invalidate_neighbours();
    // background damping brings rattlers (free spinning or bouncing
    // particles) to rest; it acts on the dynamics only, not on the packing
    s.set_background_damping(g.settling_damping_time);
    Measurements m = measure(s);
    std::size_t  rest_checks = 0;
    while (true)
      {
        if (steps % 20 == 0)
          h_step = time_step();
        s.step(h_step);
        t_local += h_step, ++steps;
        if (steps % 50 == 0)
          stop_if_asked("settling", t_local);
        if (steps % 200 == 0)
          {
            m = measure(s);
            if (!m.finite)
              throw std::runtime_error("specimen generator: the packing became unstable "
                                       "(non-finite state); reduce the time-step safety factor");
            rest_checks = m.energy_ratio < g.rest_energy_ratio ? rest_checks + 1 : 0;
            if (progress && steps % 2000 == 0)
              progress("settling", std::min(1.0, g.rest_energy_ratio / std::max(m.energy_ratio, 1e-300)));
            if (rest_checks >= 3)
              break;
          }
        if (t_local > g.max_time)
          throw std::runtime_error("specimen generator: the packing did not come to rest "
                                   "(energy ratio " + std::to_string(m.energy_ratio) +
                                   ") within the maximum time");
      }

    // the specimen at rest: positions in file order, lid on the envelope top
    const ParticleStore &P = s.particles();
    Specimen out;
    out.x.resize(P.size()), out.y.resize(P.size()), out.z.resize(P.size()),
      out.radius.resize(P.size());
    double z_top = -INFINITY, z_bottom = INFINITY;
    for (std::size_t k = 0; k < P.size(); ++k)
      {
        const std::uint32_t id = P.id[k];
        out.x[id] = P.x[k], out.y[id] = P.y[k], out.z[id] = P.z[k], out.radius[id] = P.r0[k];
        z_top    = std::max(z_top, P.z[k] + P.r0[k]);
        z_bottom = std::min(z_bottom, P.z[k] - P.r0[k]);
      }
    out.die_radius = R;
    out.bottom_z   = 0.0;
    out.top_z      = z_top;
    std::ostringstream prov;
    prov.precision(6);
    prov << "generated: " << g.particles << " particles, " << sizes.describe()
         << ", die radius " << R * 1e6 << " um, seed " << g.seed << ", cloud density "
         << g.cloud_density << ", target poured density " << g.poured_density << ", friction at rest " << g.pouring_friction << ", slow-down stress "
         << g.tamping_stress * 1e-6 << " MPa, settling stress " << g.settling_stress * 1e-6
         << " MPa, mass scaling " << p.integration.mass_scaling;
    out.provenance.push_back(prov.str());
    {
      std::ostringstream r;
      r.precision(6);
      r << "poured relative density " << m.relative_density << ", fill height " << z_top * 1e6
        << " um, coordination " << m.coordination << ", energy ratio " << m.energy_ratio;
      out.provenance.push_back(r.str());
    }
    if (report)
      {
        report->poured_relative_density = m.relative_density;
        report->height                  = z_top;
        report->simulated_time          = t_local;
        report->steps                   = steps;
        report->energy_ratio            = m.energy_ratio;
        report->coordination            = m.coordination;
      }
    (void)z_bottom;
    return out;
  }
} // namespace hotpress::dem
