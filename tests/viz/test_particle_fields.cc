// Per-particle and per-contact fields against analytic values and against
// dem::measure() (the counts must agree with history.csv).

#include "dem/engine/measurements.h"
#include "viz/display_frame.h"
#include "viz/particle_fields.h"
#include "viz_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hotpress;

namespace
{
  dem::Specimen specimen(const std::vector<std::array<double, 4>> &balls, double die_radius = 0.0,
                         double bottom = 0.0, double top = 0.0)
  {
    dem::Specimen s;
    for (const auto &b : balls)
      s.x.push_back(b[0]), s.y.push_back(b[1]), s.z.push_back(b[2]), s.radius.push_back(b[3]);
    s.die_radius = die_radius, s.bottom_z = bottom, s.top_z = top;
    return s;
  }

  dem::DemParameters elastic_parameters()
  {
    dem::DemParameters p;
    p.contact.damping_ratio = p.contact.tangential_damping_ratio = 0.0;
    p.contact.friction = p.die_wall.friction = p.punch.friction = 0.0;
    p.sintering.enabled   = false;
    p.integration.threads = 1;
    return p;
  }

  double volume(const double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
} // namespace

// Two equal spheres pressed along x: sigma_xx = l F_n / V with l = d/2, the
// rest zero; each has one contact, no bond.
TEST(ParticleFields, LoveWeberStressOfTwoPressedSpheres)
{
  const double r = 5e-6, delta = 2e-8, d = 2 * r - delta;
  dem::DemSystem sys(specimen({{-d / 2, 0, 0, r}, {d / 2, 0, 0, r}}), material::PowderMaterial{},
                     elastic_parameters());
  sys.step(1e-12); // forces from the initial overlap, positions unchanged to ~1e-20 m
  ASSERT_EQ(sys.pairs().size(), 1u);
  const double Fn = sys.pairs().fn[0];
  ASSERT_GT(Fn, 0.0);

  const viz::ContactNetwork net = viz::contact_network(sys);
  ASSERT_EQ(net.size(), 1u);
  EXPECT_DOUBLE_EQ(net.normal_force[0], Fn);
  EXPECT_EQ(net.bonded[0], 0);
  EXPECT_EQ(net.neck_radius[0], 0.0);

  const viz::ParticleFields f = viz::particle_fields(sys, net);
  ASSERT_EQ(f.size(), 2u);
  const double expected = 0.5 * d * Fn / volume(r); // compressive +
  for (std::size_t p = 0; p < 2; ++p)
    {
      EXPECT_NEAR(f.stress[p][0], expected, 1e-9 * expected);
      for (int c = 1; c < 6; ++c)
        EXPECT_NEAR(f.stress[p][c], 0.0, 1e-9 * expected) << "component " << c;
      EXPECT_EQ(f.coordination[p], 1u);
      EXPECT_EQ(f.bonded[p], 0u);
      EXPECT_EQ(f.neck_ratio[p], 0.0);
    }
}

// Unequal spheres: the lever arms split d at the radical plane,
// l_i = (d + (r_i^2 - r_j^2)/d)/2, so V_i sigma_i + V_j sigma_j = d F_n n n.
TEST(ParticleFields, UnequalSpheresSplitAtTheRadicalPlane)
{
  const double ri = 6e-6, rj = 3e-6, delta = 3e-8, d = ri + rj - delta;
  const double n[3] = {0.6, 0.0, 0.8};
  dem::DemSystem sys(specimen({{0, 0, 0, ri}, {d * n[0], d * n[1], d * n[2], rj}}),
                     material::PowderMaterial{}, elastic_parameters());
  sys.step(1e-12);
  const viz::ContactNetwork net = viz::contact_network(sys);
  ASSERT_EQ(net.size(), 1u);
  const double              Fn = net.normal_force[0];
  const viz::ParticleFields f  = viz::particle_fields(sys, net);
  const double li = 0.5 * (d + (ri * ri - rj * rj) / d);
  const std::size_t i = sys.particles().r[0] == ri ? 0 : 1; // the store may be reordered
  const std::size_t j = 1 - i;
  EXPECT_NEAR(f.stress[i][2], li * Fn * n[2] * n[2] / volume(ri), 1e-6 * Fn * ri / volume(ri));
  EXPECT_NEAR(f.stress[j][2], (d - li) * Fn * n[2] * n[2] / volume(rj), 1e-6 * Fn * rj / volume(rj));
  EXPECT_NEAR(f.stress[i][5], li * Fn * n[0] * n[2] / volume(ri), 1e-6 * Fn * ri / volume(ri)); // xz
  const double sum_zz = volume(ri) * f.stress[i][2] + volume(rj) * f.stress[j][2];
  EXPECT_NEAR(sum_zz, d * Fn * n[2] * n[2], 1e-9 * d * Fn);
}

// A particle pressed on the lower punch: lever arm r - delta along -z.
TEST(ParticleFields, WallContactEntersTheStress)
{
  const double r = 5e-6, delta = 2e-8;
  dem::DemSystem sys(specimen({{0, 0, r - delta, r}}, 20e-6, 0.0, 100e-6), material::PowderMaterial{},
                     elastic_parameters());
  sys.step(1e-12);
  const double Fn = sys.wall_contacts(dem::bottom_punch).fn.at(0);
  ASSERT_GT(Fn, 0.0);
  const viz::ParticleFields f = viz::particle_fields(sys, viz::contact_network(sys));
  EXPECT_EQ(f.wall_contacts[0], 1u);
  EXPECT_EQ(f.coordination[0], 0u);
  const double expected = (r - delta) * Fn / volume(r);
  EXPECT_NEAR(f.stress[0][2], expected, 1e-6 * expected);
  EXPECT_NEAR(f.stress[0][0], 0.0, 1e-12 * expected);
}

// A sintering pair: the bond, its neck (current = s * reference) and a/rbar.
TEST(ParticleFields, BondedPairHasItsNeck)
{
  const double r = 5e-6, delta = 5e-8, d = 2 * r - delta;
  dem::DemParameters p = elastic_parameters();
  p.sintering.enabled  = true;
  dem::DemSystem sys(specimen({{-d / 2, 0, 0, r}, {d / 2, 0, 0, r}}), material::PowderMaterial{}, p);
  sys.step(1e-12);             // the neighbour list first: the sintering state is
  sys.set_temperature(1500.0); // allocated for the contacts known when T passes T_act
  for (int k = 0; k < 5; ++k)
    sys.step(1e-9);
  ASSERT_FALSE(sys.pairs().maxwell.empty());
  ASSERT_TRUE(sys.pairs().flags[0] & dem::PairContacts::bonded);
  const viz::ContactNetwork net = viz::contact_network(sys);
  ASSERT_EQ(net.size(), 1u);
  EXPECT_EQ(net.bonded[0], 1);
  EXPECT_DOUBLE_EQ(net.neck_radius[0], sys.pairs().maxwell.neck[0] * sys.radius_scale());
  EXPECT_GT(net.neck_ratio[0], 0.0);
  EXPECT_LT(net.neck_ratio[0], 1.0);
  const viz::ParticleFields f = viz::particle_fields(sys, net);
  EXPECT_EQ(f.bonded[0], 1u);
  EXPECT_DOUBLE_EQ(f.neck_ratio[0], net.neck_ratio[0]);
  EXPECT_NEAR(f.neck_ratio[0], dem::measure(sys).mean_neck_ratio, 1e-15);
}

// The shipped specimen: counts agree with dem::measure, and the particle
// stresses sum to the branch-vector form of the specimen stress.
TEST(ParticleFields, SpecimenAgreesWithMeasurementsAndSumsToTheBranchForm)
{
  const auto                sys = viz::testing::small_pressed_system(1400.0, 10); // sintering
  const viz::ContactNetwork net = viz::contact_network(*sys);
  const viz::ParticleFields f   = viz::particle_fields(*sys, net);
  const dem::Measurements   m   = dem::measure(*sys);
  EXPECT_EQ(net.size(), m.contacts);
  std::size_t bonded = 0, coordination = 0;
  double      neck_sum = 0.0;
  for (std::size_t c = 0; c < net.size(); ++c)
    {
      bonded += net.bonded[c];
      if (net.bonded[c])
        neck_sum += net.neck_ratio[c];
    }
  EXPECT_EQ(bonded, m.bonded);
  EXPECT_GT(bonded, 0u);
  EXPECT_NEAR(neck_sum / double(bonded), m.mean_neck_ratio, 1e-12);
  for (const auto c : f.coordination)
    coordination += c;
  EXPECT_NEAR(double(coordination) / double(f.size()), m.coordination, 1e-12);

  // sum_p V_p sigma_p = sum_pairs d F n n + sum_walls l F n n
  const auto &P = sys->particles();
  viz::SymmetricTensor lhs{}, rhs{};
  for (std::size_t p = 0; p < P.size(); ++p)
    for (int c = 0; c < 6; ++c)
      lhs[c] += volume(P.r[p]) * f.stress[p][c];
  auto add = [&rhs](double w, double nx, double ny, double nz) {
    const double v[6] = {nx * nx, ny * ny, nz * nz, nx * ny, ny * nz, nx * nz};
    for (int c = 0; c < 6; ++c)
      rhs[c] += w * v[c];
  };
  for (std::size_t c = 0; c < net.size(); ++c)
    {
      const auto   i = net.i[c], j = net.j[c];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], dz = P.z[j] - P.z[i];
      const double d  = std::sqrt(dx * dx + dy * dy + dz * dz);
      add(d * net.normal_force[c], dx / d, dy / d, dz / d);
    }
  const auto &W = sys->walls();
  for (unsigned w = 0; w < dem::n_walls; ++w)
    {
      const auto &C = sys->wall_contacts(w);
      for (std::size_t k = 0; k < C.size(); ++k)
        {
          if (!(C.fn[k] > 0.0) && !C.touching[k])
            continue;
          const auto   p   = C.p[k];
          const double rho = std::hypot(P.x[p], P.y[p]);
          if (w == dem::die_wall)
            add((P.r[p] - std::max(rho + P.r[p] - W.radius, 0.0)) * C.fn[k], P.x[p] / rho, P.y[p] / rho, 0);
          else if (w == dem::bottom_punch)
            add((P.r[p] - std::max(W.z_bottom - (P.z[p] - P.r[p]), 0.0)) * C.fn[k], 0, 0, -1);
          else
            add((P.r[p] - std::max(P.z[p] + P.r[p] - W.z_top, 0.0)) * C.fn[k], 0, 0, 1);
        }
    }
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
    scale = std::max(scale, std::fabs(rhs[c]));
  ASSERT_GT(scale, 0.0);
  for (int c = 0; c < 6; ++c)
    EXPECT_NEAR(lhs[c], rhs[c], 1e-10 * scale) << "component " << c;
  // compression: the trace is positive
  EXPECT_GT(lhs[0] + lhs[1] + lhs[2], 0.0);
}

// The die frame: one scale, press axis to VTK y, the specimen inside the
// bore and between the punch faces of the real compact.
TEST(DisplayFrame, SpecimenFitsTheRealCompact)
{
  const auto   sys = viz::testing::small_pressed_system(293.15, 1);
  const double z_b = 17.5e-3, R = 10e-3, H = 5e-3;
  const viz::DisplayFrame f = viz::die_frame(*sys, z_b, R, H);
  EXPECT_TRUE(f.die_axes);
  const auto &P = sys->particles();
  double y0 = INFINITY, y1 = -INFINITY, rho = 0.0;
  for (std::size_t p = 0; p < P.size(); ++p)
    {
      const viz::Vector3 X = f.point(P.x[p], P.y[p], P.z[p]);
      const double       s = f.scale * P.r[p];
      y0 = std::min(y0, X[1] - s), y1 = std::max(y1, X[1] + s);
      rho = std::max(rho, std::hypot(X[0], X[2]) + s);
    }
  // the small specimen is taller than wide: it spans the compact height exactly
  EXPECT_NEAR(y0, z_b, 1e-9 * H);
  EXPECT_NEAR(y1, z_b + H, 1e-9 * H);
  EXPECT_LE(rho, R * (1 + 1e-12));
  // a rotation: lengths and the stress trace are kept
  const viz::Vector3 v = f.rotate(1.0, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 14.0);
  EXPECT_DOUBLE_EQ(v[1], 3.0); // z -> VTK y
  const viz::SymmetricTensor s  = {1, 2, 3, 4, 5, 6};
  const viz::SymmetricTensor sr = f.rotate(s);
  EXPECT_DOUBLE_EQ(sr[0] + sr[1] + sr[2], 6.0);
  EXPECT_DOUBLE_EQ(sr[1], 3.0); // sigma_zz -> sigma_YY
  // Q sigma Q^T for Q = [[1,0,0],[0,0,1],[0,-1,0]]: YZ = -sigma_zy, XZ = -sigma_xy, XY = sigma_xz
  EXPECT_DOUBLE_EQ(sr[3], 6.0);
  EXPECT_DOUBLE_EQ(sr[4], -5.0);
  EXPECT_DOUBLE_EQ(sr[5], -4.0);
  EXPECT_THROW(viz::die_frame(*sys, z_b, 0.0, H), std::invalid_argument);
}
