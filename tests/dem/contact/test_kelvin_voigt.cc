// Unit tests of the Kelvin-Voigt law (dem/contact/kelvin_voigt.h) as it is
// composed of HertzNormal, NormalDamping and CoulombFriction: the Hertz
// closed form, the damping coefficient, no tension, the Coulomb cap, the
// tangential stiffness choices, the energy; that a wall contact through the
// law equals a pair contact with an infinite partner; and the parts of the
// sintering law the engine shares with it (broken-bond overlap, tangential
// Maxwell element).

#include "dem/contact/contact_kinematics.h"
#include "dem/contact/kelvin_voigt.h"
#include "dem/contact/maxwell_sintering.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hotpress::dem;

namespace
{
  const double E_star = 100e9, G_star = 40e9, m_star = 2e-3, R_star = 1.5e-6;

  KelvinVoigt law(const double xi, const double mu, const double xi_t = 0.0,
                  const TangentialStiffness t = TangentialStiffness::mindlin, const double ratio = 0.8)
  {
    return KelvinVoigt(NormalDamping(xi), CoulombFriction(mu, xi_t), t, ratio);
  }

  /// A contact along z with overlap delta, normal rate vn and tangential velocity vt.
  ContactKinematics along_z(const double delta, const double vn, const Vec3d &vt = {})
  {
    ContactKinematics c;
    c.n     = {0.0, 0.0, 1.0};
    c.delta = delta;
    c.vn    = vn;
    c.vt    = vt;
    return c;
  }

  double norm(const Vec3d &a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
} // namespace

TEST(KelvinVoigt, StaticNormalForceIsHertz)
{
  const KelvinVoigt kv = law(0.3, 0.3);
  for (const double delta : {1e-10, 1e-9, 2e-8})
    {
      Vec3d                    spring{};
      const double             a_H = std::sqrt(R_star * delta);
      const KelvinVoigt::Force f =
        kv.force(along_z(delta, 0.0), delta, a_H, {E_star, G_star, m_star}, spring, 1e-3);
      const double F_hertz = 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(delta, 1.5);
      EXPECT_NEAR(f.normal, F_hertz, 1e-12 * F_hertz);
      EXPECT_NEAR(f.k_n, 2.0 * E_star * std::sqrt(R_star * delta), 1e-12 * f.k_n);
      EXPECT_NEAR(f.k_t, 8.0 * G_star * a_H, 1e-12 * f.k_t) << "Mindlin";
      EXPECT_EQ(norm(f.tangential), 0.0);
      EXPECT_FALSE(f.sliding);
      // the pair's stored sqrt(R*) gives the same contact radius
      EXPECT_NEAR(HertzNormal::contact_radius_from_sqrt(std::sqrt(R_star), delta), a_H, 1e-15 * a_H);
    }
}

TEST(KelvinVoigt, DampingIsTwoXiSqrtMkAndNeverPulls)
{
  const double      xi = 0.4, delta = 1e-8, a_H = std::sqrt(R_star * delta);
  const KelvinVoigt kv = law(xi, 0.0);
  Vec3d             spring{};
  const double      k_n = 2.0 * E_star * a_H;
  const double      Fe  = 2.0 / 3.0 * k_n * delta;
  const double      c_n = 2.0 * xi * std::sqrt(m_star * k_n);
  EXPECT_DOUBLE_EQ(kv.damping().coefficient(m_star, k_n), c_n);
  for (const double vn : {1e-6, -1e-6})
    {
      const KelvinVoigt::Force f =
        kv.force(along_z(delta, vn), delta, a_H, {E_star, G_star, m_star}, spring, 1e-3);
      EXPECT_NEAR(f.normal, Fe + c_n * vn, 1e-12 * Fe) << "vn = " << vn;
    }
  // separating fast enough that F_e + F_d < 0: no tension
  const double             vn_pull = -2.0 * Fe / c_n;
  const KelvinVoigt::Force f =
    kv.force(along_z(delta, vn_pull), delta, a_H, {E_star, G_star, m_star}, spring, 1e-3);
  EXPECT_EQ(f.normal, 0.0);
}

TEST(KelvinVoigt, TangentialForceSticksBelowAndSlidesOnTheCoulombCap)
{
  const double      mu = 0.3, delta = 1e-8, a_H = std::sqrt(R_star * delta), dt = 1e-3;
  const KelvinVoigt kv = law(0.0, mu);
  const double      Fn = HertzNormal::force(E_star, R_star, delta);
  const double      kt = 8.0 * G_star * a_H;
  // stick: one small step of slip gives the spring force -k_t v_t dt
  {
    Vec3d                    spring{};
    const Vec3d              vt{1e-9, 0.0, 0.0};
    const KelvinVoigt::Force f =
      kv.force(along_z(delta, 0.0, vt), delta, a_H, {E_star, G_star, m_star}, spring, dt);
    EXPECT_FALSE(f.sliding);
    EXPECT_NEAR(f.tangential.x, -kt * vt.x * dt, 1e-12 * kt * vt.x * dt);
    EXPECT_NEAR(spring.x, vt.x * dt, 1e-24);
  }
  // slide: a large slip is capped at mu F_n, opposite to the slip
  {
    Vec3d                    spring{};
    const Vec3d              vt{0.0, -1.0, 0.0};
    const KelvinVoigt::Force f =
      kv.force(along_z(delta, 0.0, vt), delta, a_H, {E_star, G_star, m_star}, spring, dt);
    EXPECT_TRUE(f.sliding);
    EXPECT_NEAR(norm(f.tangential), mu * Fn, 1e-12 * mu * Fn);
    EXPECT_GT(f.tangential.y, 0.0);
    EXPECT_NEAR(-kt * spring.y, f.tangential.y, 1e-12 * mu * Fn) << "the spring holds the capped force";
  }
}

TEST(KelvinVoigt, TangentialStiffnessChoices)
{
  const double      delta = 1e-8, a_H = std::sqrt(R_star * delta);
  const double      k_n   = KelvinVoigt::normal_stiffness(E_star, a_H);
  const KelvinVoigt mindlin = law(0.3, 0.3, 0.0, TangentialStiffness::mindlin);
  const KelvinVoigt ratio   = law(0.3, 0.3, 0.0, TangentialStiffness::ratio, 0.7);
  EXPECT_DOUBLE_EQ(k_n, 2.0 * E_star * a_H);
  EXPECT_NEAR(mindlin.tangential_stiffness(G_star, a_H, k_n), 8.0 * G_star * a_H, 1e-6);
  EXPECT_DOUBLE_EQ(ratio.tangential_stiffness(G_star, a_H, k_n), 0.7 * k_n);
  // from k_n alone (wall contacts in the time step): the same stiffnesses
  EXPECT_NEAR(mindlin.tangential_stiffness_from_normal(E_star, G_star, k_n),
              mindlin.tangential_stiffness(G_star, a_H, k_n), 1e-12 * k_n);
  EXPECT_DOUBLE_EQ(ratio.tangential_stiffness_from_normal(E_star, G_star, k_n), 0.7 * k_n);
  EXPECT_THROW(law(0.3, 0.3, 0.0, TangentialStiffness::ratio, 0.0), std::invalid_argument);
  EXPECT_THROW(law(1.5, 0.3), std::invalid_argument) << "NormalDamping validates xi";
  EXPECT_THROW(law(0.3, -0.1), std::invalid_argument) << "CoulombFriction validates mu";
}

TEST(KelvinVoigt, EnergyIsTheIntegralOfTheHertzForce)
{
  const double delta = 2e-8;
  const double F     = HertzNormal::force(E_star, R_star, delta);
  EXPECT_NEAR(KelvinVoigt::elastic_energy(E_star, R_star, delta), 0.4 * F * delta, 1e-12 * F * delta);
  const double k_n = HertzNormal::stiffness(E_star, R_star, delta);
  EXPECT_NEAR(KelvinVoigt::elastic_energy_from_stiffness(E_star, R_star, k_n),
              KelvinVoigt::elastic_energy(E_star, R_star, delta), 1e-10 * F * delta);
}

TEST(KelvinVoigt, WallPathEqualsPairPathWithAnInfinitePartner)
{
  // a spinning particle pressed onto the lower punch face, through the law
  // with R* = r, m* = m; against the same particle on a sphere of radius
  // 1e6 r moving with the face, with R* and m* of the pair
  const double      r = 2e-6, delta = 1e-8, m = 3e-3, dt = 1e-3;
  const KelvinVoigt kv = law(0.3, 0.5, 0.2);
  const BodyMotion  b{{2e-7, -1e-7, -4e-7}, {0.05, 0.08, 0.0}};
  const double      v_face = 1e-7;

  const ContactKinematics cw = wall_kinematics(face_below(r - delta, r, 0.0, v_face), r, b);
  Vec3d                   spring_w{};
  const KelvinVoigt::Force fw = kv.force(cw, cw.delta, HertzNormal::contact_radius(r, cw.delta),
                                         {E_star, G_star, m}, spring_w, dt);

  const double            R  = 1e6 * r;
  const ContactKinematics cp = pair_kinematics(pair_separation({0, 0, r - delta}, r, {0, 0, -R}, R),
                                               r, R, b, {{0, 0, v_face}, {0, 0, 0}});
  Vec3d                   spring_p{};
  const double            R_pair = effective_radius(r, R), m_pair = effective_mass(m, 1e30);
  const KelvinVoigt::Force fp =
    kv.force(cp, cp.delta, HertzNormal::contact_radius(R_pair, cp.delta), {E_star, G_star, m_pair},
             spring_p, dt);

  EXPECT_GT(fw.normal, 0.0);
  EXPECT_NEAR(fp.normal, fw.normal, 1e-5 * fw.normal);
  EXPECT_NEAR(fp.k_n, fw.k_n, 1e-5 * fw.k_n);
  EXPECT_NEAR(fp.k_t, fw.k_t, 1e-5 * fw.k_t);
  EXPECT_GT(norm(fw.tangential), 0.0);
  EXPECT_NEAR(fp.tangential.x, fw.tangential.x, 1e-5 * norm(fw.tangential));
  EXPECT_NEAR(fp.tangential.y, fw.tangential.y, 1e-5 * norm(fw.tangential));
  EXPECT_EQ(fp.sliding, fw.sliding);
}

TEST(MaxwellSintering, BrokenBondSeesTheOverlapAboutItsViscousOffset)
{
  MaxwellState st;
  st.delta_v = 4e-9; // at T0
  EXPECT_DOUBLE_EQ(MaxwellSintering::broken_bond_overlap(st, 1e-8, 1.01), 1e-8 - 4e-9 * 1.01);
  EXPECT_LT(MaxwellSintering::broken_bond_overlap(st, 3e-9, 1.0), 0.0) << "apart about the offset";
}

TEST(MaxwellSintering, TangentialElementIsTheScalarRelaxationPerComponent)
{
  const double eta = 2e3, k = 5e4, dt = 0.02;
  const Vec3d  F0{1e-6, -2e-6, 0.0}, vt{1e-9, 3e-9, 0.0};
  const Vec3d  F = MaxwellSintering::relax(F0, eta, k, vt, dt);
  // the force opposes the slip: relax() at the rate -v_t
  EXPECT_NEAR(F.x, MaxwellSintering::relax(F0.x, eta, k, -vt.x, dt), 1e-20);
  EXPECT_NEAR(F.y, MaxwellSintering::relax(F0.y, eta, k, -vt.y, dt), 1e-20);
  EXPECT_EQ(F.z, 0.0);
  // limits: no viscosity forgets the force at once; dt >> tau reaches -eta v_t
  const Vec3d none = MaxwellSintering::relax(F0, 0.0, k, vt, dt);
  EXPECT_EQ(none.x, 0.0);
  const Vec3d slow = MaxwellSintering::relax(F0, eta, k, vt, 1e6 * eta / k);
  EXPECT_NEAR(slow.y, -eta * vt.y, 1e-18);
  EXPECT_DOUBLE_EQ(MaxwellSintering::decay(eta, k, dt), std::exp(-k * dt / eta));
}
