// Unit tests of the DEM engine: the laws wired into the pair and wall loops,
// integration, symmetry and threads (the contact kernels:
// test_contact_kernels.cc; the neighbour lists: test_neighbour_lists.cc).

#include "dem/engine/dem_system.h"
#include "dem/contact/hertz_normal.h"
#include "dem/engine/measurements.h"
#include "dem/contact/normal_damping.h"
#include "dem/specimen/random.h"
#include "dem_test_utils.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <memory>

#include <cmath>

using namespace hotpress;
using namespace hotpress::dem;
using namespace hotpress::dem::testing;

namespace
{
  /// Head-on collision of two equal spheres; returns the restitution coefficient.
  double simulate_restitution(const double xi, const double v0, const double dt_factor = 0.02)
  {
    const double r = 2.5e-6;
    DemParameters p = frictionless_undamped();
    p.contact.damping_ratio = xi;
    DemSystem s(make_specimen({{0, 0, 0, r}, {2 * r + 1e-9, 0, 0, r}}), material::PowderMaterial{}, p);
    auto &P = s.particles_mutable();
    P.vx[0] = v0, P.vx[1] = -v0;
    // time step well below the contact time at this impact speed
    const double m     = 1.0 / P.inv_mass[0];
    const double E     = s.pair_modulus();
    const double R     = r / 2;
    const double mstar = m / 2;
    const double K     = 4.0 / 3.0 * E * std::sqrt(R);
    const double t_c   = 3.21 * std::pow(mstar * mstar / (K * K * 2 * v0), 0.2); // Hertz contact time
    const double dt    = dt_factor * t_c;
    bool touched = false;
    for (int n = 0; n < 200000; ++n)
      {
        s.step(dt);
        const double gap = P.x[1] - P.x[0] - 2 * r;
        if (gap < 0)
          touched = true;
        if (touched && gap > 1e-9)
          break;
      }
    EXPECT_TRUE(touched);
    return (P.vx[1] - P.vx[0]) / (2 * v0);
  }

  /// The same collision integrated independently (RK4, 1-D, fine step).
  double reference_restitution(const double xi, const double v0)
  {
    const material::PowderMaterial mat;
    const double r = 2.5e-6, beta = 1e17;
    const double m = mat.theoretical_density * 4.0 / 3.0 * M_PI * r * r * r * beta;
    const double T0 = mat.reference_temperature;
    const double E  = effective_modulus(mat.E(T0), mat.nu(T0), mat.E(T0), mat.nu(T0));
    const double mstar = m / 2, R = r / 2;
    auto force = [&](double d, double v) {
      if (d <= 0)
        return 0.0;
      const double k = 2 * E * std::sqrt(R * d);
      return std::max(2.0 / 3.0 * k * d + 2 * xi * std::sqrt(mstar * k) * v, 0.0);
    };
    double d = 0.0, v = 2 * v0; // overlap and its rate
    const double K = 4.0 / 3.0 * E * std::sqrt(R);
    const double dt = 1e-4 * std::pow(mstar * mstar / (K * K * 2 * v0), 0.2);
    for (int n = 0; n < 10000000 && d >= 0.0; ++n)
      {
        auto acc = [&](double dd, double vv) { return -force(dd, vv) / mstar; };
        const double k1d = v, k1v = acc(d, v);
        const double k2d = v + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1d, v + 0.5 * dt * k1v);
        const double k3d = v + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2d, v + 0.5 * dt * k2v);
        const double k4d = v + dt * k3v, k4v = acc(d + dt * k3d, v + dt * k3v);
        d += dt / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (d > 0 && force(d, v) == 0.0 && v < 0)
          break; // separated (no tension)
      }
    return -v / (2 * v0);
  }

  /// A jittered cubic lattice of n^3 spheres of radius 1.4..1.6 um, spacing
  /// 3 um, so neighbours overlap by up to ~0.1 um (a compressed cluster).
  std::vector<Ball> compressed_cluster(const int n, const std::uint64_t seed)
  {
    Random            rng(seed);
    std::vector<Ball> balls;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c)
          balls.push_back({3e-6 * a + 2e-8 * rng.uniform(), 3e-6 * b + 2e-8 * rng.uniform(),
                           3e-6 * c + 2e-8 * rng.uniform(), 1.5e-6 + 2e-8 * rng.uniform()});
    return balls;
  }


} // namespace

TEST(DemSystem, StaticPairForceIsHertzAndOpposite)
{
  const double r1 = 2e-6, r2 = 3e-6, delta = 2e-8;
  DemSystem    s(make_specimen({{0, 0, 0, r1}, {0.6 * (r1 + r2 - delta), 0.8 * (r1 + r2 - delta), 0, r2}}),
                 material::PowderMaterial{}, frictionless_undamped());
  s.step(1e-12);
  const auto  &P      = s.particles();
  const double R_star = r1 * r2 / (r1 + r2);
  const double F      = HertzNormal::force(s.pair_modulus(), R_star, delta);
  // the particle order is spatial: find which is which by radius
  const int a = P.r0[0] == r1 ? 0 : 1, b = 1 - a;
  EXPECT_NEAR(P.fx[a], -0.6 * F, 1e-6 * F);
  EXPECT_NEAR(P.fy[a], -0.8 * F, 1e-6 * F);
  EXPECT_NEAR(P.fx[b], 0.6 * F, 1e-6 * F);
  EXPECT_DOUBLE_EQ(P.fx[a] + P.fx[b], 0.0);
  EXPECT_DOUBLE_EQ(P.fy[a] + P.fy[b], 0.0);
}

TEST(DemSystem, RestitutionFollowsDampingRatioIndependentOfSpeed)
{
  double e_prev = 0.0;
  for (const double e_nominal : {0.3, 0.5, 0.7, 0.9})
    {
      // the damping ratio whose unclamped Hertz law restitutes exactly e_nominal
      const double xi    = NormalDamping::damping_ratio_for_restitution(e_nominal);
      // impact speeds of quasi-static DEM with beta = 1e17 (overlaps 1e-3 .. 3e-2 r)
      const double e_ref = reference_restitution(xi, 1e-9);
      const double e1    = simulate_restitution(xi, 1e-9);
      const double e2    = simulate_restitution(xi, 1e-7);
      EXPECT_NEAR(e1, e_ref, 0.005) << "against the independent RK4 solution, xi = " << xi;
      EXPECT_NEAR(e2, e1, 0.005) << "restitution must not depend on the impact speed";
      // no tension: the attractive tail of the unclamped law is cut, so e rises a little
      EXPECT_GE(e1, e_nominal - 0.005);
      EXPECT_LT(e1, e_nominal + 0.1);
      EXPECT_GT(e1, e_prev) << "restitution must rise as damping falls";
      e_prev = e1;
    }
  EXPECT_NEAR(simulate_restitution(0.0, 1e-8), 1.0, 1e-3);
}

TEST(DemSystem, EnergyDriftIsBoundedWithoutDampingOrFriction)
{
  // a compressed cluster released in free space, elastic contacts only
  const std::vector<Ball> balls = compressed_cluster(4, 7);
  DemSystem    s(make_specimen(balls), material::PowderMaterial{}, frictionless_undamped());
  s.step(1e-6);
  const double E0 = total_energy(s);
  ASSERT_GT(E0, 0.0);
  double emax = E0, emin = E0;
  for (int n = 0; n < 4000; ++n)
    {
      s.step(0.5 * s.stable_time_step());
      if (n % 50 == 0)
        {
          const double E = total_energy(s);
          emax = std::max(emax, E), emin = std::min(emin, E);
        }
    }
  EXPECT_LT((emax - emin) / E0, 0.02);
}

TEST(DemSystem, MomentumIsConservedWithFrictionAndDamping)
{
  Random                  rng(11);
  const std::vector<Ball> balls = compressed_cluster(4, 11);
  DemParameters p;
  p.sintering.enabled = false;
  DemSystem s(make_specimen(balls), material::PowderMaterial{}, p);
  auto     &P = s.particles_mutable();
  for (std::size_t k = 0; k < P.size(); ++k)
    P.vx[k] = 1e-8 * (rng.uniform() - 0.5), P.wz[k] = 1e-3 * (rng.uniform() - 0.5);
  auto momentum = [&]() {
    std::array<double, 6> L{};
    for (std::size_t k = 0; k < P.size(); ++k)
      {
        const double m = 1 / P.inv_mass[k], I = 1 / P.inv_inertia[k];
        L[0] += m * P.vx[k], L[1] += m * P.vy[k], L[2] += m * P.vz[k];
        // angular momentum about the origin: r x m v + I w
        L[3] += m * (P.y[k] * P.vz[k] - P.z[k] * P.vy[k]) + I * P.wx[k];
        L[4] += m * (P.z[k] * P.vx[k] - P.x[k] * P.vz[k]) + I * P.wy[k];
        L[5] += m * (P.x[k] * P.vy[k] - P.y[k] * P.vx[k]) + I * P.wz[k];
      }
    return L;
  };
  const auto L0 = momentum();
  double     scale_p = 0, scale_l = 0;
  for (std::size_t k = 0; k < P.size(); ++k)
    scale_p += std::fabs(P.vx[k] / P.inv_mass[k]), scale_l += std::fabs(P.wz[k] / P.inv_inertia[k]);
  for (int n = 0; n < 500; ++n)
    s.step(s.stable_time_step());
  const auto L1 = momentum();
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(L1[c], L0[c], 1e-10 * scale_p) << "linear momentum " << c;
  // angular momentum: the leap-frog offsets r and v by half a step; loose bound
  EXPECT_NEAR(L1[5], L0[5], 1e-3 * (scale_l + scale_p * 12e-6));
}

TEST(DemSystem, WallContactEqualsPairContactWithInfinitePartner)
{
  // a particle pressed onto the lower punch, against the same particle
  // pressed onto a sphere a million times larger (and as stiff as the wall)
  const double r = 2e-6, delta = 1e-8;
  DemParameters p = frictionless_undamped();
  p.punch.youngs_modulus = p.die_wall.youngs_modulus = 183e9; // same material
  p.punch.poisson_ratio = p.die_wall.poisson_ratio = material::PowderMaterial{}.nu(293.15);
  DemSystem wall(make_specimen({{0, 0, r - delta, r}}, 1.0, 0.0, 1.0), material::PowderMaterial{}, p);
  wall.walls().present = {{false, true, false}};
  wall.invalidate_neighbours();
  wall.step(1e-12);
  const double R_big = 1e6 * r;
  DemSystem    pair(make_specimen({{0, 0, r - delta, r}, {0, 0, -R_big, R_big}}), material::PowderMaterial{}, p);
  pair.step(1e-12);
  const auto &Pw = wall.particles();
  const auto &Pp = pair.particles();
  const int   small = Pp.r0[0] == r ? 0 : 1;
  EXPECT_NEAR(Pw.fz[0], Pp.fz[small], 1e-5 * std::fabs(Pp.fz[small]));
  EXPECT_NEAR(wall.reactions().normal_force[bottom_punch], Pw.fz[0], 1e-12 * Pw.fz[0]);
  EXPECT_NEAR(Pw.fz[0], HertzNormal::force(wall.wall_modulus(bottom_punch), r, delta), 1e-9 * Pw.fz[0]);
}

TEST(DemSystem, ObliqueWallImpactGainsNoEnergy)
{
  for (const double mu : {0.0, 0.3, 1.0})
    for (const double xi : {0.0, 0.3})
      {
        const double  r = 2e-6;
        DemParameters p;
        p.sintering.enabled              = false;
        p.contact.damping_ratio          = xi;
        p.contact.tangential_damping_ratio = xi;
        p.punch.friction                 = mu;
        DemSystem s(make_specimen({{0, 0, r + 1e-9, r}}, 1.0, 0.0, 1.0), material::PowderMaterial{}, p);
        s.walls().present = {{false, true, false}};
        s.invalidate_neighbours();
        auto &P = s.particles_mutable();
        P.vx[0] = 1e-8, P.vz[0] = -1e-8, P.wy[0] = 3e-3; // oblique with backspin
        const double E0 = total_energy(s);
        const double dt = 0.02 * s.stable_time_step();
        bool touched = false;
        for (int n = 0; n < 400000; ++n)
          {
            s.step(dt);
            if (P.z[0] < r)
              touched = true;
            if (touched && P.z[0] > r + 1e-9)
              break;
          }
        ASSERT_TRUE(touched);
        const double E1 = total_energy(s);
        EXPECT_LE(E1, E0 * (1 + 1e-3)) << "mu = " << mu << ", xi = " << xi;
        EXPECT_GT(P.vz[0], 0.0);
      }
}

TEST(DemSystem, TheAutomaticThreadCountIsOneBelowTheParticleThreshold)
{
  // threads = 0: one thread for a specimen below 'threads from particles',
  // all cores from it on; an explicit count is kept
  const Specimen spec = make_specimen(random_cloud(50, 3, 16e-6, 20e-6));
  auto           threads = [&](const int requested, const int from) {
    DemParameters p;
    p.integration.threads                = requested;
    p.integration.threads_from_particles = from;
    return DemSystem(spec, material::PowderMaterial{}, p).threads();
  };
  EXPECT_EQ(threads(0, 51), 1);
  EXPECT_EQ(threads(0, 50), omp_get_max_threads());
  EXPECT_EQ(threads(0, 1), omp_get_max_threads());
  EXPECT_EQ(threads(2, 1000), 2);
  EXPECT_EQ(threads(1, 1), 1);
}

TEST(DemSystem, ResultsDoNotDependOnTheThreadCount)
{
  const std::vector<Ball> balls = random_cloud(320, 5, 20e-6, 30e-6);
  std::vector<double> z1, z2;
  for (int threads : {1, 2})
    {
      DemParameters p;
      p.sintering.enabled   = false;
      p.integration.threads = threads;
      DemSystem s(make_specimen(balls, 18e-6, 0.0, 20e-6), material::PowderMaterial{}, p);
      for (int n = 0; n < 300; ++n)
        {
          s.walls().v_top = -2e-8; // the engine moves the punch by v dt
          s.step(0.05);
        }
      (threads == 1 ? z1 : z2) = s.particles().z;
    }
  ASSERT_EQ(z1.size(), z2.size());
  for (std::size_t k = 0; k < z1.size(); ++k)
    ASSERT_EQ(z1[k], z2[k]) << "particle " << k; // bitwise
}

TEST(DemSystem, RestoredStateContinuesBitwiseLikeTheOriginal)
{
  // the basis of the iterated coupling's trial and commit: save, run, restore,
  // run again -> the same trajectory, bit for bit (also with sintering on)
  const std::vector<Ball> balls = random_cloud(200, 7, 18e-6, 25e-6);
  DemParameters p;
  p.integration.threads = 1;
  DemSystem s(make_specimen(balls, 16e-6, 0.0, 18e-6), material::PowderMaterial{}, p);
  auto advance = [&s](int n, double T) {
    for (int k = 0; k < n; ++k)
      {
        s.set_temperature(T);
        s.walls().v_top = -2e-8; // the engine moves the punch by v dt
        s.step(0.05);
      }
  };
  advance(100, 300.0);
  const material::PowderMaterial m;
  const double         hot = m.activation_temperature + 300.0;
  advance(50, hot); // sintering state exists now
  const DemSystem::State saved = s.save_state();
  advance(100, hot);
  const std::vector<double> z1 = s.particles().z, x1 = s.particles().x;
  const auto                bonds1 = s.counters().bonds_formed;
  s.restore_state(saved);
  advance(100, hot);
  EXPECT_EQ(s.counters().bonds_formed, bonds1);
  EXPECT_GT(bonds1, 0u);
  for (std::size_t k = 0; k < z1.size(); ++k)
    {
      ASSERT_EQ(s.particles().z[k], z1[k]) << "particle " << k; // bitwise
      ASSERT_EQ(s.particles().x[k], x1[k]) << "particle " << k;
    }
}

// set_mass_scaling (docs/model.md section 6.6): the masses, inertias and pair
// effective masses are bitwise those of a system built at the new beta; made
// heavier the particles keep their momenta, made lighter their velocities (the
// kinetic energy never rises); the stable step scales with sqrt(beta); beta is
// part of the saved state.
TEST(DemSystem, MassScalingSwitchKeepsMomentaAndMatchesASystemBuiltAtIt)
{
  Random                  rng(5);
  const std::vector<Ball> balls = compressed_cluster(3, 5);
  DemParameters           p;
  p.sintering.enabled = false;
  DemParameters p15 = p;
  p15.integration.mass_scaling = 1e15;
  DemSystem s(make_specimen(balls), material::PowderMaterial{}, p);
  DemSystem built(make_specimen(balls), material::PowderMaterial{}, p15);
  s.step(1e-6), built.step(1e-6); // contact lists built
  auto &P = s.particles_mutable();
  for (std::size_t k = 0; k < P.size(); ++k)
    P.vx[k] = 1e-8 * (rng.uniform() - 0.5), P.wy[k] = 1e-3 * (rng.uniform() - 0.5);
  const double dt17 = s.stable_time_step();
  const auto   v0 = P.vx, w0 = P.wy;
  const double ke17 = measure(s).kinetic_energy;

  s.set_mass_scaling(1e15); // lighter: velocities kept
  EXPECT_EQ(s.mass_scaling(), 1e15);
  for (std::size_t k = 0; k < P.size(); ++k)
    {
      ASSERT_EQ(P.inv_mass[k], built.particles().inv_mass[k]);
      ASSERT_EQ(P.inv_inertia[k], built.particles().inv_inertia[k]);
      ASSERT_EQ(P.vx[k], v0[k]);
    }
  for (std::size_t c = 0; c < s.pairs().m_star.size(); ++c)
    ASSERT_EQ(s.pairs().m_star[c], built.pairs().m_star[c]);
  EXPECT_NEAR(s.stable_time_step() / dt17, 0.1, 1e-9);
  EXPECT_NEAR(measure(s).kinetic_energy / ke17, 0.01, 1e-9);

  const DemSystem::State saved = s.save_state();
  s.set_mass_scaling(1e17); // heavier: momenta kept
  for (std::size_t k = 0; k < P.size(); ++k)
    {
      EXPECT_NEAR(P.vx[k], 0.01 * v0[k], 1e-12 * std::fabs(v0[k]));
      EXPECT_NEAR(P.wy[k], 0.01 * w0[k], 1e-12 * std::fabs(w0[k]));
    }
  EXPECT_NEAR(measure(s).kinetic_energy / ke17, 1e-4, 1e-12);
  EXPECT_NEAR(s.stable_time_step(), dt17, 1e-9 * dt17);
  s.restore_state(saved);
  EXPECT_EQ(s.mass_scaling(), 1e15);
  EXPECT_NEAR(s.stable_time_step() / dt17, 0.1, 1e-9);
}

TEST(DemSystem, EqualPeriodMassScalingMakesTheSmallParticlesHeavierByTheSquareOfTheRadiusRatio)
{
  // radii r, 2r, 4r: the median is 2r; the particle of radius r gets
  // (2r/r)^2 = 4 times the scaled mass, the others none more (docs/model.md 6.6)
  const double            r = 1e-6;
  const std::vector<Ball> balls = {{0, 0, 0, r}, {10 * r, 0, 0, 2 * r}, {30 * r, 0, 0, 4 * r}};
  DemParameters           off;
  off.sintering.enabled = false;
  DemParameters on = off;
  on.integration.equal_period_mass_scaling = IntegrationParameters::EqualPeriod::on;
  DemSystem a(make_specimen(balls), material::PowderMaterial{}, off);
  DemSystem b(make_specimen(balls), material::PowderMaterial{}, on);
  auto ratios = [&]() {
    std::vector<std::pair<double, double>> q; // (radius, inv_mass off / on)
    for (std::size_t k = 0; k < a.particles().size(); ++k)
      for (std::size_t l = 0; l < b.particles().size(); ++l)
        if (b.particles().r0[l] == a.particles().r0[k])
          q.push_back({a.particles().r0[k], a.particles().inv_mass[k] / b.particles().inv_mass[l]});
    return q;
  };
  for (int pass = 0; pass < 2; ++pass)
    {
      for (const auto &[radius, f] : ratios())
        EXPECT_NEAR(f, radius < 1.5 * r ? 4.0 : 1.0, 1e-12) << "radius " << radius << ", pass " << pass;
      // a switch of beta keeps the per-particle factor
      a.set_mass_scaling(1e15), b.set_mass_scaling(1e15);
    }
}

// Switching the equal-period factor at run time ('below activation'): the
// particle made heavier keeps its momentum, made lighter its velocity (no
// kinetic energy added), the others are untouched, and switching back gives
// bitwise the masses of a system built without it (docs/model.md 6.6).
TEST(DemSystem, EqualPeriodSwitchKeepsMomentaWhenHeavierAndVelocitiesWhenLighter)
{
  const double            r = 1e-6;
  const std::vector<Ball> balls = {{0, 0, 0, r}, {10 * r, 0, 0, 2 * r}, {30 * r, 0, 0, 4 * r}};
  DemParameters           p;
  p.sintering.enabled = false;
  DemSystem s(make_specimen(balls), material::PowderMaterial{}, p);
  const DemSystem built(make_specimen(balls), material::PowderMaterial{}, p);
  EXPECT_FALSE(s.equal_period());
  auto &P = s.particles_mutable();
  for (std::size_t k = 0; k < P.size(); ++k)
    P.vx[k] = 1e-3 * double(k + 1), P.wz[k] = 2e-3 * double(k + 1);
  const auto   before = P;
  const double dt0    = s.stable_time_step();
  s.set_equal_period(true);
  EXPECT_TRUE(s.equal_period());
  for (std::size_t k = 0; k < P.size(); ++k)
    {
      const double f = before.r0[k] < 1.5 * r ? 4.0 : 1.0; // (2r/r)^2 for the smallest
      EXPECT_NEAR(before.inv_mass[k] / P.inv_mass[k], f, 1e-12) << k;
      EXPECT_NEAR(P.vx[k] / P.inv_mass[k], before.vx[k] / before.inv_mass[k], 1e-12 * before.vx[k] / before.inv_mass[k])
        << "momentum of " << k;
      EXPECT_NEAR(P.wz[k] / P.inv_inertia[k], before.wz[k] / before.inv_inertia[k],
                  1e-12 * before.wz[k] / before.inv_inertia[k])
        << "angular momentum of " << k;
    }
  EXPECT_GT(s.stable_time_step(), dt0); // the smallest no longer set the step alone
  const auto heavy = P;
  s.set_equal_period(false);
  EXPECT_FALSE(s.equal_period());
  for (std::size_t k = 0; k < P.size(); ++k)
    {
      EXPECT_EQ(P.inv_mass[k], built.particles().inv_mass[k]) << k;
      EXPECT_EQ(P.inv_inertia[k], built.particles().inv_inertia[k]) << k;
      EXPECT_EQ(P.vx[k], heavy.vx[k]) << "velocity kept by " << k;
    }
  // beta switches keep working on top of the factor
  s.set_equal_period(true), s.set_mass_scaling(1e15), s.set_equal_period(false);
  DemSystem light(make_specimen(balls), material::PowderMaterial{}, p);
  light.set_mass_scaling(1e15);
  for (std::size_t k = 0; k < P.size(); ++k)
    EXPECT_EQ(P.inv_mass[k], light.particles().inv_mass[k]) << k;
}

// The time-step floor (docs/model.md section 6.6, time step in detail): a
// contact of the two smallest particles at 1e-3 of the smallest radius, for
// a loose cloud whose impacts its contacts cannot foresee; a packing with at
// least 'floor coordination' contacts per particle is stepped by its own
// contacts.
TEST(DemSystem, TimeStepFloorAppliesToALooseCloudNotToAPacking)
{
  const double      r = 1.5e-6;
  std::vector<Ball> cloud, lattice;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        {
          cloud.push_back({3.0 * r * a, 3.0 * r * b, 3.0 * r * c, r});
          // neighbours overlap by 2e-5 r, far below the floor's 1e-3 r: soft contacts
          const double h = 2.0 * r * (1.0 - 1e-5);
          lattice.push_back({h * a, h * b, h * c, r});
        }
  DemParameters p = frictionless_undamped();
  auto step_of = [&](const std::vector<Ball> &balls, const double coordination) {
    DemParameters q                  = p;
    q.integration.floor_coordination = coordination;
    DemSystem s(make_specimen(balls), material::PowderMaterial{}, q);
    s.step(1e-9); // contact lists built
    return s.stable_time_step();
  };
  const double floor_dt = step_of(cloud, 2.0); // no contacts: the floor
  EXPECT_LT(floor_dt, p.integration.max_time_step);
  EXPECT_EQ(step_of(cloud, 0.0), p.integration.max_time_step) << "no floor, no contact: the cap";
  EXPECT_EQ(step_of(cloud, INFINITY), floor_dt);
  // the lattice has 54 contacts for 27 particles (coordination 4 >= 2): its own step
  const double own = step_of(lattice, 2.0), floored = step_of(lattice, INFINITY);
  EXPECT_EQ(floored, floor_dt) << "the floor binds the soft contacts when forced";
  EXPECT_GT(own, 2.0 * floored) << "the packing's soft contacts allow a longer step";
  EXPECT_EQ(step_of(lattice, 5.0), floored) << "coordination 4 < 5: the floor applies";
}

// Mass conservation with the triple overlaps (docs/model.md section 4.8): in a
// packing pressed until three spheres share volume, the balance to third
// order keeps the solid volume counted to third order, and it is not the
// balance of the lenses alone (whose particles grow more: the lenses
// subtract the shared volume twice).
TEST(DemSystem, MassConservationCountsTheVolumeThreeSpheresShareOnce)
{
  const std::vector<Ball> balls = random_cloud(120, 11, 14e-6, 16e-6);
  const material::PowderMaterial m;
  auto run = [&](const bool triples) {
    DemParameters p                        = DemParameters{};
    p.integration.threads                  = 1;
    p.sintering.mass_conservation_interval = 1;
    p.sintering.activation_interval        = 0.0;
    p.sintering.maximum_growth_per_step    = 1e-2;
    p.sintering.triple_overlaps            = triples;
    DemSystem s(make_specimen(balls, 12e-6, 0.0, 14e-6), material::PowderMaterial{}, p);
    for (int k = 0; k <= 6000; ++k)
      {
        s.set_temperature(k < 100 ? 300.0 : m.activation_temperature + 500.0);
        s.walls().v_top = -4e-8;
        s.step(0.05);
      }
    double growth = 0.0;
    for (const double g : s.particles().growth)
      growth += g - 1.0;
    return std::make_tuple(s.solid_volume() / s.mass_volume(), growth / double(balls.size()));
  };
  const auto [ratio3, growth3] = run(true);
  const auto [ratio2, growth2] = run(false);
  std::printf("solid/mass volume %.3e / %.3e, mean growth %.4e / %.4e (third order / lenses)\n",
              ratio3 - 1.0, ratio2 - 1.0, growth3, growth2);
  EXPECT_NEAR(ratio3, 1.0, 1e-4) << "the solid volume to third order kept";
  EXPECT_NEAR(ratio2, 1.0, 1e-4) << "the solid volume of the lenses kept";
  EXPECT_GT(growth2 - growth3, 0.01 * growth2) << "the shared volume counted once: less growth";
}

// Mass conservation every 'interval' steps (docs/model.md section 4.8): the
// radii change only at the sweeps, and a sweep every 10 steps follows the
// balance of a sweep every step.
TEST(DemSystem, MassConservationSweepsEveryIntervalSteps)
{
  const std::vector<Ball> balls = random_cloud(120, 11, 14e-6, 16e-6);
  const material::PowderMaterial m;
  auto run = [&](const unsigned interval, std::vector<std::vector<double>> *radii) {
    DemParameters p                            = DemParameters{};
    p.integration.threads                      = 1;
    p.sintering.mass_conservation_interval     = interval;
    p.sintering.activation_interval            = 0.0;
    p.sintering.maximum_growth_per_step        = 1e-2; // the limiter idle: the balance alone
    DemSystem s(make_specimen(balls, 12e-6, 0.0, 14e-6), material::PowderMaterial{}, p);
    for (int k = 0; k <= 400; ++k) // the last step (400) sweeps with either interval
      {
        s.set_temperature(k < 100 ? 300.0 : m.activation_temperature + 500.0);
        s.walls().v_top = -4e-8;
        s.step(0.05);
        if (radii && k >= 100)
          radii->push_back(s.particles().r);
      }
    return std::make_pair(s.solid_volume(), s.mass_volume());
  };
  std::vector<std::vector<double>> r10;
  const auto [V10, M10] = run(10, &r10);
  const auto [V1, M1]   = run(1, nullptr);
  // steps 100..400 ran hot: the radii change only at steps that are multiples of 10
  std::size_t changes = 0, off_sweep = 0;
  for (std::size_t k = 1; k < r10.size(); ++k)
    if (r10[k] != r10[k - 1])
      {
        ++changes;
        const std::size_t step = 100 + k; // the step's count before it (what the sweep tests)
        if (step % 10 != 0)
          ++off_sweep;
      }
  EXPECT_GT(changes, 10u) << "the bonded particles grew";
  EXPECT_EQ(off_sweep, 0u) << "a radius changed between two sweeps";
  EXPECT_NEAR(V10 / M10, 1.0, 1e-4) << "solid volume kept with a sweep every 10 steps";
  EXPECT_NEAR(V1 / M1, 1.0, 1e-5) << "solid volume kept with a sweep every step";
}
