// Unit tests of the DEM engine's neighbour lists: the list against a brute
// force search, when the lists are rebuilt (the particles' motion relative
// to the walls' affine motion), and that nothing depends on the skin or on
// when the rebuilds come (bonds stay listed until their separation limit
// breaks them; docs/model.md sections 4.7 and 6.6).

#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/specimen/random.h"
#include "dem_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace hotpress;
using namespace hotpress::dem;
using namespace hotpress::dem::testing;

TEST(DemSystem, NeighbourListEqualsBruteForce)
{
  Random            rng(3);
  std::vector<Ball> balls;
  for (int k = 0; k < 400; ++k)
    {
      const double u = rng.uniform();
      const double r = 0.75e-6 * std::exp(2.5 * u * u * u); // 0.75 .. 9.1 um
      balls.push_back({40e-6 * rng.uniform(), 40e-6 * rng.uniform(), 60e-6 * rng.uniform(), r});
    }
  DemParameters p = frictionless_undamped();
  DemSystem     s(make_specimen(balls), material::PowderMaterial{}, p);
  s.step(1e-12); // builds the list
  const auto &P    = s.particles();
  const double skin = p.integration.skin;
  std::set<std::pair<std::uint32_t, std::uint32_t>> brute, listed;
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t j = i + 1; j < P.size(); ++j)
      {
        const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], dz = P.z[j] - P.z[i];
        if (std::sqrt(dx * dx + dy * dy + dz * dz) < P.r[i] + P.r[j] + skin)
          brute.insert({i, j});
      }
  for (std::size_t k = 0; k < s.pairs().size(); ++k)
    listed.insert({s.pairs().i[k], s.pairs().j[k]});
  EXPECT_EQ(listed, brute);
  EXPECT_GT(brute.size(), 100u);
}

TEST(DemSystem, ABondPulledApartBreaksAtTheSeparationLimitWhateverTheSkin)
{
  // Two bonded spheres, hot (a flowing bond: its tension relaxes and never
  // breaks it), pulled apart at a constant speed: the bond breaks when the
  // gap passes the separation limit, not when a neighbour rebuild happens to
  // find the pair beyond the skin.
  const material::PowderMaterial m;
  const double                   r = 2e-6, v = 1e-7, dt = 0.01; // the gap opens by 2 nm a step
  struct Break
  {
    int           step = -1;
    double        gap  = 0.0;
    std::uint64_t rebuilds = 0;
  };
  auto pull = [&](const double skin) {
    DemParameters p                 = frictionless_undamped();
    p.sintering.enabled             = true;
    p.sintering.activation_interval = 0.0;
    p.integration.skin              = skin;
    DemSystem s(make_specimen({{0, 0, 0, r}, {2 * r - 2e-8, 0, 0, r}}), m, p);
    s.set_temperature(m.activation_temperature + 300.0);
    auto &P = s.particles_mutable();
    for (int k = 0; k < 5; ++k)
      s.step(dt);
    EXPECT_EQ(measure(s).bonded, 1u) << "the touching pair bonded";
    Break b;
    for (int k = 0; k < 400 && b.step < 0; ++k)
      {
        P.vx[0] = -v, P.vx[1] = v, P.vy[0] = P.vy[1] = P.vz[0] = P.vz[1] = 0.0;
        s.step(dt);
        if (s.counters().bonds_broken > 0)
          b.step = k, b.gap = P.x[1] - P.x[0] - P.r[0] - P.r[1];
      }
    b.rebuilds = s.counters().rebuilds + s.counters().list_extensions;
    return b;
  };
  const double limit = DemParameters{}.sintering.bond_separation_limit * (1.0 + 1e-2); // (r(T)/r0 about 1.01)
  const Break  fine = pull(0.05e-6), wide = pull(2e-6);
  ASSERT_GE(fine.step, 0) << "the bond broke";
  EXPECT_EQ(fine.step, wide.step) << "the same step whatever the skin";
  EXPECT_GT(fine.rebuilds, wide.rebuilds + 3) << "the small skin updated the lists while the gap opened";
  EXPECT_GT(fine.gap, 0.99 * DemParameters{}.sintering.bond_separation_limit);
  EXPECT_LT(fine.gap, limit + 2.0 * 2.0 * v * dt) << "broken within a step of the limit";
}

TEST(DemSystem, SinteringResultsDoNotDependOnTheSkinNorOnTheRebuilds)
{
  // A packing compacted, heated through the activation and sintered under a
  // moving punch, then pulled by it: bitwise the same with any skin and with
  // a rebuild every step (the list holds more or fewer pairs apart; no
  // state may depend on when it was built).
  const std::vector<Ball>        balls = random_cloud(160, 13, 16e-6, 22e-6);
  const material::PowderMaterial m;
  struct Run
  {
    std::vector<double> x, z, r;
    std::uint64_t       rebuilds = 0, broken = 0, bonded = 0;
    std::size_t         stale_R = 0;
  };
  auto run = [&](const double skin, const bool rebuild_every_step) {
    DemParameters p;
    p.integration.threads = 1;
    p.integration.skin    = skin;
    DemSystem s(make_specimen(balls, 14e-6, 0.0, 16e-6), m, p);
    for (int k = 0; k < 500; ++k)
      {
        s.set_temperature(k < 100 ? 300.0 : m.activation_temperature + (k < 200 ? 75.0 : 400.0));
        s.walls().v_top = k < 400 ? -3e-8 : 3e-8;
        if (rebuild_every_step)
          s.invalidate_neighbours();
        s.step(0.05);
      }
    Run out{s.particles().x, s.particles().z, s.particles().r, s.counters().rebuilds, s.counters().bonds_broken,
            measure(s).bonded};
    // R* of every contact follows its particles' growth, bit for bit as a rebuild computes it
    const PairContacts &C = s.pairs();
    for (std::size_t k = 0; k < C.size(); ++k)
      out.stale_R += C.sqrt_R0[k] != s.particles().sqrt_reference_reduced_radius(C.i[k], C.j[k]);
    return out;
  };
  const Run base = run(0.3e-6, false), wide = run(1.0e-6, false), every = run(0.3e-6, true);
  ASSERT_GT(base.bonded, 30u) << "the packing sintered";
  EXPECT_GT(base.rebuilds, wide.rebuilds) << "the skins made different lists";
  EXPECT_EQ(every.rebuilds, 500u);
  EXPECT_EQ(base.stale_R, 0u) << "contacts whose R* lags their particles' growth";
  for (const Run *o : {&wide, &every})
    {
      EXPECT_EQ(base.x, o->x) << "bitwise";
      EXPECT_EQ(base.z, o->z) << "bitwise";
      EXPECT_EQ(base.r, o->r) << "bitwise (the radii's growth)";
      EXPECT_EQ(base.broken, o->broken);
    }
}

TEST(DemSystem, ListsFollowTheWallsAffineMotionWithoutRebuilds)
{
  // A cloud carried affinely by the walls (the axial compaction of a die
  // run, the die's radial expansion): its relative motion is nil, the lists
  // stay valid far beyond the plain displacement bound, and every contact
  // that forms is listed.
  const std::vector<Ball> balls = random_cloud(300, 17, 16e-6, 40e-6);
  DemParameters           p     = frictionless_undamped();
  DemSystem               s(make_specimen(balls, 12e-6, -1e-6, 42e-6), material::PowderMaterial{}, p);
  auto                   &P = s.particles_mutable();
  const double            skin = p.integration.skin, H0 = s.walls().z_top - s.walls().z_bottom;
  const double            z_b  = s.walls().z_bottom;
  const std::vector<double> x0 = P.x, y0 = P.y, z0 = P.z;
  double                  travel = 0.0;
  std::size_t             touching_seen = 0;
  for (int k = 1; k <= 400; ++k)
    {
      // axial strain -0.1 % a step, radial +0.005 %: the walls and the particles together
      const double l_z = 1.0 - 1e-3 * k, l_r = 1.0 + 5e-5 * k;
      s.walls().z_top  = z_b + l_z * H0;
      s.walls().radius = 12e-6 * l_r;
      for (std::size_t q = 0; q < P.size(); ++q)
        {
          P.x[q] = l_r * x0[q], P.y[q] = l_r * y0[q], P.z[q] = z_b + l_z * (z0[q] - z_b);
          P.vx[q] = P.vy[q] = P.vz[q] = P.wx[q] = P.wy[q] = P.wz[q] = 0.0;
        }
      s.step(1e-12); // the forces of the state, no motion
      travel = (1.0 - l_z) * H0;
      // every touching pair is listed
      std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
      for (std::size_t c = 0; c < s.pairs().size(); ++c)
        listed.insert({s.pairs().i[c], s.pairs().j[c]});
      for (std::uint32_t i = 0; i < P.size(); ++i)
        for (std::uint32_t j = i + 1; j < P.size(); ++j)
          {
            const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], dz = P.z[j] - P.z[i];
            if (dx * dx + dy * dy + dz * dz < (P.r[i] + P.r[j]) * (P.r[i] + P.r[j]))
              {
                ++touching_seen;
                ASSERT_TRUE(listed.count({i, j})) << "pair " << i << "-" << j << " touches unlisted, step " << k;
              }
          }
      // every particle touching a wall is listed for it
      for (unsigned w = 0; w < n_walls; ++w)
        {
          std::set<std::uint32_t> on(s.wall_contacts(w).p.begin(), s.wall_contacts(w).p.end());
          for (std::uint32_t q = 0; q < P.size(); ++q)
            if (wall_partner(w, s.walls(), P.x[q], P.y[q], P.z[q], P.wall_radius(q)).delta > 0.0)
              ASSERT_TRUE(on.count(q)) << "particle " << q << " touches wall " << w << " unlisted, step " << k;
        }
    }
  EXPECT_GT(travel, 50.0 * skin) << "the top moved far beyond the skin";
  EXPECT_GT(touching_seen, 1000u) << "contacts formed under the compaction";
  // the plain bound would rebuild every skin/2 of the top's travel (> 100
  // times); relative to the walls' motion a rebuild comes once the strain
  // times the pair reach exceeds the skin
  EXPECT_LT(s.counters().rebuilds, 40u);
  EXPECT_GT(s.counters().rebuilds, 2u) << "the strain does call for rebuilds";
}

TEST(DemSystem, AFastParticleInAPackingAtRestExtendsTheListsInsteadOfRebuildingThem)
{
  // Spheres at rest on a grid in a die, one of them shot through the others
  // (a rattler, and the particles it knocks on): the few that move far get
  // their new neighbours listed, the others keep their references; every
  // contact is listed at every step, and the motion is bitwise that of a
  // rebuild at every step.
  Random            rng(5);
  std::vector<Ball> balls;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int c = 0; c < 6; ++c)
        balls.push_back({5.5e-6 * (a - 2), 5.5e-6 * (b - 2), 3e-6 + 5.5e-6 * c, 1.2e-6 + 1.2e-6 * rng.uniform()});
  struct Run
  {
    std::vector<double> x, y, z;
    std::uint64_t       rebuilds = 0, extensions = 0;
    std::size_t         contacts = 0;
  };
  auto run = [&](const bool rebuild_every_step) {
    DemParameters p = frictionless_undamped();
    DemSystem     s(make_specimen(balls, 19e-6, 0.0, 36e-6), material::PowderMaterial{}, p);
    s.set_gravity(0.0);
    auto        &P  = s.particles_mutable();
    const double dt = 0.5 * s.stable_time_step();
    P.vx[0] = P.vy[0] = P.vz[0] = 3e-8 / dt; // 0.05 um a step, along the grid's diagonal
    Run out;
    for (int k = 0; k < 1500; ++k)
      {
        if (rebuild_every_step)
          {
            s.invalidate_neighbours();
            s.step(dt);
            continue;
          }
        // the lists the step used, against the positions its forces came from
        const std::vector<double> x = P.x, y = P.y, z = P.z;
        s.step(dt);
        std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
        for (std::size_t c = 0; c < s.pairs().size(); ++c)
          listed.insert({s.pairs().i[c], s.pairs().j[c]});
        for (std::uint32_t i = 0; i < P.size(); ++i)
          for (std::uint32_t j = i + 1; j < P.size(); ++j)
            {
              const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
              if (dx * dx + dy * dy + dz * dz < (P.r[i] + P.r[j]) * (P.r[i] + P.r[j]))
                {
                  ++out.contacts;
                  EXPECT_TRUE(listed.count({i, j})) << "pair " << i << "-" << j << " touched unlisted, step " << k;
                }
            }
        for (unsigned w = 0; w < n_walls; ++w)
          {
            std::set<std::uint32_t> on(s.wall_contacts(w).p.begin(), s.wall_contacts(w).p.end());
            for (std::uint32_t q = 0; q < P.size(); ++q)
              if (wall_partner(w, s.walls(), x[q], y[q], z[q], P.wall_radius(q)).delta > 0.0)
                {
                  ++out.contacts;
                  EXPECT_TRUE(on.count(q)) << "particle " << q << " touched wall " << w << " unlisted, step " << k;
                }
          }
      }
    out.x = P.x, out.y = P.y, out.z = P.z;
    out.rebuilds = s.counters().rebuilds, out.extensions = s.counters().list_extensions;
    return out;
  };
  const Run extended = run(false), rebuilt = run(true);
  EXPECT_GT(extended.contacts, 100u) << "the fast particle hit others and the walls";
  EXPECT_GT(extended.extensions, 20u);
  EXPECT_LT(extended.rebuilds, 5u) << "the plain bound would rebuild every 0.15 um of the fast particle's travel";
  EXPECT_EQ(rebuilt.rebuilds, 1500u);
  EXPECT_EQ(extended.x, rebuilt.x) << "bitwise";
  EXPECT_EQ(extended.y, rebuilt.y) << "bitwise";
  EXPECT_EQ(extended.z, rebuilt.z) << "bitwise";
}
