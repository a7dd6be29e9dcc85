// Unit tests of the contact kernels (pair_kernel.cc, wall_kernel.cc): the
// same laws on vector lanes as the general loops (pair_forces.cc,
// wall_forces.cc), other rounding; results independent of the thread count.
// The triple kernel (triple_kernel.cc): the closed form on vector lanes.

#include "dem/engine/dem_system.h"
#include "dem/contact/triple_overlap.h"
#include "dem/engine/measurements.h"
#include "dem/engine/triple_kernel.h"
#include "dem_test_utils.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <utility>
#include <vector>

using namespace hotpress;
using namespace hotpress::dem;
using namespace hotpress::dem::testing;

namespace
{
  /// A cold packing of 200 particles pressed by the general loops for 200
  /// steps, then one step more from that same state by three systems: the
  /// general loops on one thread, the kernels on one and on two threads.
  std::vector<std::unique_ptr<DemSystem>> one_pressed_step_three_ways()
  {
    const std::vector<Ball> balls = random_cloud(200, 7, 18e-6, 25e-6);
    auto make = [&](const bool kernel, const int threads) {
      DemParameters p;
      p.sintering.enabled         = false;
      p.integration.threads       = threads;
      p.integration.vector_kernel = kernel;
      return std::make_unique<DemSystem>(make_specimen(balls, 16e-6, 0.0, 18e-6), material::PowderMaterial{}, p);
    };
    const auto press = [](DemSystem &s, const int steps) {
      for (int k = 0; k < steps; ++k)
        {
          s.walls().v_top = -2e-8;
          s.step(0.05);
        }
    };
    auto base = make(false, 1);
    press(*base, 200);
    const DemSystem::State state = base->save_state();
    std::vector<std::unique_ptr<DemSystem>> runs;
    for (const auto &[kernel, threads] : {std::pair{false, 1}, std::pair{true, 1}, std::pair{true, 2}})
      {
        runs.push_back(make(kernel, threads));
        runs.back()->restore_state(state);
        press(*runs.back(), 1);
      }
    return runs;
  }
} // namespace

// The wall contacts on vector lanes (wall_kernel.cc) against the scalar
// loop (wall_forces.cc): the same law, other rounding (no FMA contraction).
// A cold packing pressed into the die; after one step from the same state
// every wall contact's force and torque agree to rounding, the touching
// sets are the same, and two threads give the same bits as one.
TEST(DemSystem, WallKernelFollowsTheScalarWallLoopAndIgnoresTheThreadCount)
{
  const auto  runs     = one_pressed_step_three_ways();
  std::size_t touching = 0;
  double      worst = 0.0, scale = 0.0;
  for (unsigned w = 0; w < n_walls; ++w)
    {
      const WallContacts &a = runs[0]->wall_contacts(w), &b = runs[1]->wall_contacts(w), &c = runs[2]->wall_contacts(w);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        {
          EXPECT_EQ(a.touching[k], b.touching[k]) << "wall " << w << " contact " << k;
          touching += a.touching[k];
          for (const auto m : {&WallContacts::fx, &WallContacts::fy, &WallContacts::fz, &WallContacts::tx,
                               &WallContacts::ty, &WallContacts::tz, &WallContacts::fn, &WallContacts::kn})
            {
              worst = std::max(worst, std::fabs((a.*m)[k] - (b.*m)[k]));
              scale = std::max(scale, std::fabs((a.*m)[k]));
              EXPECT_EQ((b.*m)[k], (c.*m)[k]) << "bitwise 1 against 2 threads, wall " << w << " contact " << k;
            }
        }
    }
  std::printf("[wall kernel] %zu touching wall contacts, largest difference to the scalar loop %.2e of the largest value\n",
              touching, worst / scale);
  ASSERT_GT(touching, 20u) << "the packing touches the walls";
  EXPECT_LT(worst, 1e-12 * scale) << "rounding only";
  if (engine_contracts_fma()) // (without FMA both paths round alike: the same bits)
    EXPECT_GT(worst, 0.0) << "the two paths are distinct code";
}

// The cold state's contact kernel (pair_kernel.cc: every contact, the
// touching ones compacted onto vector lanes) against the general loop, one
// step from the same pressed state: the same touching contacts, every
// contact's spring and normal force and every particle's force and torque
// agree to rounding, and two threads give the same bits as one.
TEST(DemSystem, ColdKernelFollowsTheGeneralLoopAndIgnoresTheThreadCount)
{
  const auto runs = one_pressed_step_three_ways();
  const PairContacts &a = runs[0]->pairs(), &b = runs[1]->pairs(), &c = runs[2]->pairs();
  ASSERT_EQ(a.size(), b.size());
  std::size_t touching = 0, springs = 0;
  double      worst = 0.0, scale = 0.0;
  // contacts: the springs and normal forces, each against its largest value
  // (the overlap of a barely touching pair cancels to few digits)
  for (const auto m : {&PairContacts::sx, &PairContacts::sy, &PairContacts::sz, &PairContacts::fn})
    {
      double largest = 0.0, diff = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k)
        {
          largest = std::max(largest, std::fabs((a.*m)[k]));
          diff    = std::max(diff, std::fabs((a.*m)[k] - (b.*m)[k]));
          EXPECT_EQ((b.*m)[k], (c.*m)[k]) << "bitwise 1 against 2 threads, contact " << k;
        }
      EXPECT_LT(diff, 1e-12 * largest) << "rounding only";
    }
  for (std::size_t k = 0; k < a.size(); ++k)
    {
      EXPECT_EQ(a.flags[k], b.flags[k]) << "contact " << k;
      EXPECT_EQ(b.flags[k], c.flags[k]) << "contact " << k;
      touching += (a.flags[k] & PairContacts::touching) != 0;
      springs += a.sx[k] != 0.0;
    }
  const ParticleStore &pa = runs[0]->particles(), &pb = runs[1]->particles(), &pc = runs[2]->particles();
  for (std::size_t p = 0; p < pa.size(); ++p)
    for (const auto m : {&ParticleStore::fx, &ParticleStore::fy, &ParticleStore::fz, &ParticleStore::tx,
                         &ParticleStore::ty, &ParticleStore::tz, &ParticleStore::x, &ParticleStore::vx})
      {
        worst = std::max(worst, std::fabs((pa.*m)[p] - (pb.*m)[p]));
        scale = std::max(scale, std::fabs((pa.*m)[p]));
        EXPECT_EQ((pb.*m)[p], (pc.*m)[p]) << "bitwise 1 against 2 threads, particle " << p;
      }
  std::printf("[cold kernel] %zu touching of %zu contacts (%zu springs), largest difference to the general loop "
              "%.2e of the largest value\n", touching, a.size(), springs, worst / scale);
  ASSERT_GT(touching, 100u) << "the packing is pressed";
  ASSERT_GT(springs, 100u) << "the friction springs are loaded";
  ASSERT_LT(touching, a.size()) << "some listed contacts are apart";
  EXPECT_LT(worst, 1e-12 * scale) << "rounding only";
  if (engine_contracts_fma()) // (without FMA both paths round alike: the same bits)
    EXPECT_GT(worst, 0.0) << "the two paths are distinct code";
}

// The bonds' kernel (pair_kernel.cc) against the general loop: the same
// laws on vector lanes, other rounding. A packing pressed cold, then hot
// through the smooth activation (the bonds' fading friction spring), past
// it, and across its end: the kernel's trajectories are the same for one
// and two threads bit for bit, and follow the general loop's to rounding.
TEST(DemSystem, BondKernelFollowsTheGeneralLoopAndIgnoresTheThreadCount)
{
  // (the walls go through their kernel too with 'vector kernel': the paths
  // then differ by the rounding of both)
  const std::vector<Ball>        balls = random_cloud(200, 7, 18e-6, 25e-6);
  const material::PowderMaterial m;
  struct Run
  {
    std::vector<double> x, z;
    std::uint64_t       kernel_bonds = 0, bonded = 0;
    std::size_t         bond_springs = 0; ///< bonds with a friction spring or torque product left
  };
  // 100 cold steps, then T_mid for 150 steps and T_hot for 150
  auto run = [&](const bool kernel, const int threads, const double T_mid, const double T_hot) {
    DemParameters p;
    p.integration.threads       = threads;
    p.integration.vector_kernel = kernel;
    DemSystem s(make_specimen(balls, 16e-6, 0.0, 18e-6), material::PowderMaterial{}, p);
    for (int k = 0; k < 400; ++k)
      {
        s.set_temperature(k < 100 ? 300.0 : k < 250 ? T_mid : T_hot);
        s.walls().v_top = -2e-8;
        s.step(0.05);
      }
    Run r;
    r.x = s.particles().x, r.z = s.particles().z;
    r.kernel_bonds = s.counters().kernel_bonds;
    r.bonded       = measure(s).bonded;
    const PairContacts &P = s.pairs();
    for (std::size_t k = 0; k < P.size(); ++k)
      r.bond_springs += (P.flags[k] & PairContacts::bonded) &&
                        (P.sx[k] != 0.0 || P.sy[k] != 0.0 || P.sz[k] != 0.0 || P.cx[k] != 0.0 ||
                         P.cy[k] != 0.0 || P.cz[k] != 0.0);
    return r;
  };
  // w < 1 (75 K into the 150 K activation interval), w = 1 at once, and w < 1
  // then w = 1 (the fading springs cleared once the interval has ended)
  const double T_act = m.activation_temperature;
  for (const auto &[T_mid, T_hot] : {std::pair{T_act + 75.0, T_act + 75.0}, std::pair{T_act + 300.0, T_act + 300.0},
                                      std::pair{T_act + 75.0, T_act + 300.0}})
    {
      const Run one = run(true, 1, T_mid, T_hot), two = run(true, 2, T_mid, T_hot), general = run(false, 1, T_mid, T_hot);
      if (T_hot > T_act + 150.0)
        {
          EXPECT_EQ(one.bond_springs, 0u) << "after the activation interval a bond has no friction spring";
          EXPECT_EQ(general.bond_springs, 0u);
        }
      ASSERT_GT(one.bonded, 20u) << "the packing sintered";
      EXPECT_GT(one.kernel_bonds, 300u * one.bonded / 2) << "the kernel took the bonds";
      EXPECT_EQ(general.kernel_bonds, 0u);
      EXPECT_EQ(one.x, two.x) << "bitwise, T = " << T_mid << ", " << T_hot;
      EXPECT_EQ(one.z, two.z) << "bitwise, T = " << T_mid << ", " << T_hot;
      double worst = 0.0;
      for (std::size_t p = 0; p < one.z.size(); ++p)
        worst = std::max({worst, std::fabs(one.z[p] - general.z[p]), std::fabs(one.x[p] - general.x[p])});
      // (the paths round apart by ~1e-16 m; a bond whose gap crosses the
      // separation limit then breaks a step apart in the two, and the
      // packing's rearrangement carries that on: measured up to 4.9e-12 m)
      EXPECT_LT(worst, 2e-11) << "m, T = " << T_mid << ", " << T_hot << " (the particles are 2-8 um)";
      EXPECT_GT(worst, 0.0) << "the two paths are distinct code";
    }
}

TEST(TripleKernel, EachTriangleGetsTheSameBitsInAnyLaneAndFollowsTheScalarForm)
{
  // 37 triangles (generic and not), then the same in reverse order after one
  // more: each moves between the vector body and the scalar remainder
  std::mt19937_64                        g(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 6>>     in;
  while (in.size() < 37)
    {
      const double rp = 0.5 + u(g), ra = 0.5 + u(g), rb = 0.5 + u(g);
      const double dpa = (rp + ra) * (0.7 + 0.3 * u(g)), dpb = (rp + rb) * (0.7 + 0.3 * u(g)),
                   dab = (ra + rb) * (0.7 + 0.3 * u(g));
      if (dab < dpa + dpb && dpa < dab + dpb && dpb < dpa + dab)
        in.push_back({rp, ra, rb, dpa, dpb, dab});
    }
  hotpress::dem::TripleBatch forward, backward;
  for (std::size_t e = 0; e < in.size(); ++e)
    forward.push(std::uint32_t(e), 0, 0, in[e][0], in[e][1], in[e][2], in[e][3], in[e][4], in[e][5]);
  backward.push(0, 0, 0, 1.0, 1.0, 1.0, 1.5, 1.5, 1.5);
  for (std::size_t e = in.size(); e-- > 0;)
    backward.push(std::uint32_t(e), 0, 0, in[e][0], in[e][1], in[e][2], in[e][3], in[e][4], in[e][5]);
  hotpress::dem::compute_triple_faces(forward);
  hotpress::dem::compute_triple_faces(backward);
  int generic = 0;
  for (std::size_t e = 0; e < in.size(); ++e)
    {
      const std::size_t b = in.size() - e; // its place in backward
      EXPECT_EQ(forward.generic[e], backward.generic[b]);
      if (forward.generic[e] == 0.0)
        continue;
      ++generic;
      EXPECT_EQ(forward.volume[e], backward.volume[b]) << e;
      EXPECT_EQ(forward.area_p[e], backward.area_p[b]) << e;
      EXPECT_EQ(forward.area_a[e], backward.area_a[b]) << e;
      EXPECT_EQ(forward.area_b[e], backward.area_b[b]) << e;
      const hotpress::dem::Triple t{in[e][0], in[e][1], in[e][2], in[e][3], in[e][4], in[e][5]};
      hotpress::dem::Triple::Faces f{};
      ASSERT_TRUE(t.faces(f));
      EXPECT_NEAR(forward.volume[e], f.volume, 1e-12 * f.volume + 1e-15);
      EXPECT_NEAR(forward.area_p[e], f.area_p, 1e-12 * f.area_p + 1e-15);
    }
  EXPECT_GT(generic, 10);
  EXPECT_LT(generic, int(in.size())) << "some not generic";
}
