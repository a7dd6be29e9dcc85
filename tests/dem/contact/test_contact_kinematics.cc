// Unit tests of the contact kinematics (dem/contact/contact_kinematics.h):
// pair and wall contacts against hand-computed cases and against the
// rigid-body velocity of the contact point, v + w x (arm), with rotation.

#include "dem/contact/contact_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hotpress::dem;

namespace
{
  Vec3d cross(const Vec3d &a, const Vec3d &b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  double dot(const Vec3d &a, const Vec3d &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  Vec3d  scaled(const Vec3d &a, const double f) { return {f * a.x, f * a.y, f * a.z}; }
  Vec3d  plus(const Vec3d &a, const Vec3d &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  Vec3d  minus(const Vec3d &a, const Vec3d &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

  void expect_near(const Vec3d &a, const Vec3d &b, const double tol, const char *what)
  {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
  }
} // namespace

TEST(ContactKinematics, PairByHand)
{
  // d = 4 along (0.6, 0.8, 0), r_i = 2.5, r_j = 2: delta = 0.5,
  // l_i = (4 + 0.5 * 4.5 / 4) / 2 = 2.28125, l_j = 1.71875
  const double         r_i = 2.5, r_j = 2.0;
  const PairSeparation s   = pair_separation({1, 2, 3}, r_i, {1 + 2.4, 2 + 3.2, 3}, r_j);
  EXPECT_FALSE(s.separated());
  EXPECT_NEAR(s.overlap(), 0.5, 1e-15);
  const BodyMotion        b_i{{1, 0, 0}, {0, 0, 2}}, b_j{{0, 1, 0}, {0, 0, -1}};
  const ContactKinematics c = pair_kinematics(s, r_i, r_j, b_i, b_j);
  expect_near(c.n, {0.6, 0.8, 0.0}, 1e-15, "normal from i to j");
  EXPECT_NEAR(c.delta, 0.5, 1e-15);
  EXPECT_NEAR(c.l_i, 2.28125, 1e-15);
  EXPECT_NEAR(c.l_j, 1.71875, 1e-15);
  // a = l_i w_i + l_j w_j = (0, 0, 2.84375); v_r = (1, -1, 0) + a x n = (-1.275, 0.70625, 0)
  EXPECT_NEAR(c.vn, -0.2, 1e-14) << "separating";
  expect_near(c.vt, {-1.155, 0.86625, 0.0}, 1e-14, "tangential velocity");
  // the contact point is on the radical plane: l_i^2 - r_i^2 = l_j^2 - r_j^2
  EXPECT_NEAR(c.l_i * c.l_i - r_i * r_i, c.l_j * c.l_j - r_j * r_j, 1e-13);
}

TEST(ContactKinematics, PairMatchesRigidBodyVelocityOfTheContactPoint)
{
  const double r_i = 1.3e-6, r_j = 2.1e-6;
  const Vec3d  x_i{0.2e-6, -0.4e-6, 1.0e-6};
  const Vec3d  dir{0.48, -0.6, 0.64}; // unit
  const Vec3d  x_j = plus(x_i, scaled(dir, r_i + r_j - 3e-8));
  const BodyMotion b_i{{1e-3, -2e-3, 0.5e-3}, {300.0, -150.0, 700.0}};
  const BodyMotion b_j{{-0.7e-3, 0.4e-3, 1.1e-3}, {-250.0, 420.0, 90.0}};
  const PairSeparation    s = pair_separation(x_i, r_i, x_j, r_j);
  const ContactKinematics c = pair_kinematics(s, r_i, r_j, b_i, b_j);
  expect_near(c.n, dir, 1e-12, "normal");
  EXPECT_NEAR(c.delta, 3e-8, 1e-20);
  EXPECT_NEAR(c.l_i + c.l_j, r_i + r_j - 3e-8, 1e-20);
  // velocities of the contact point as a point of i and as a point of j
  const Vec3d v_ci = plus(b_i.v, cross(b_i.w, scaled(c.n, c.l_i)));
  const Vec3d v_cj = plus(b_j.v, cross(b_j.w, scaled(c.n, -c.l_j)));
  const Vec3d v_r  = minus(v_ci, v_cj);
  EXPECT_NEAR(c.vn, dot(v_r, c.n), 1e-15);
  expect_near(c.vt, minus(v_r, scaled(c.n, dot(v_r, c.n))), 1e-15, "v_t");
  EXPECT_NEAR(dot(c.vt, c.n), 0.0, 1e-18);
  // the closing rate is minus the rate of the centre distance
  EXPECT_NEAR(c.vn, -dot(minus(b_j.v, b_i.v), c.n), 1e-15);
}

TEST(ContactKinematics, SeparatedPairs)
{
  EXPECT_TRUE(pair_separation({0, 0, 0}, 1.0, {2.0, 0, 0}, 1.0).separated()) << "just touching";
  EXPECT_TRUE(pair_separation({0, 0, 0}, 1.0, {0, 3.0, 0}, 1.0).separated());
  EXPECT_NEAR(pair_separation({0, 0, 0}, 1.0, {0, 3.0, 0}, 1.0).overlap(), -1.0, 1e-15);
}

TEST(ContactKinematics, BoreByHand)
{
  // particle at rho = 5 (3, 4), r = 1, bore R = 5.5 expanding at 0.1
  const WallPartner w = bore_partner(3.0, 4.0, 1.0, 5.5, 0.1);
  EXPECT_NEAR(w.delta, 0.5, 1e-15);
  expect_near(w.n, {0.6, 0.8, 0.0}, 1e-15, "outward radial normal");
  expect_near(w.velocity, {0.06, 0.08, 0.0}, 1e-16, "wall velocity dR/dt n");
  const BodyMotion        b{{0.1, 0.2, 0.3}, {0.0, 0.0, 2.0}};
  const ContactKinematics c = wall_kinematics(w, 1.0, b);
  EXPECT_NEAR(c.l_i, 0.5, 1e-15) << "lever arm r - delta";
  EXPECT_EQ(c.l_j, 0.0);
  // v_r = v - v_w + w x (l n) = (0.04, 0.12, 0.3) + (-0.8, 0.6, 0)
  const Vec3d v_r{0.04 - 0.8, 0.12 + 0.6, 0.3};
  EXPECT_NEAR(c.vn, dot(v_r, w.n), 1e-15);
  expect_near(c.vt, minus(v_r, scaled(w.n, c.vn)), 1e-15, "v_t");
  // on the axis the normal is the x axis
  const WallPartner axis = bore_partner(0.0, 0.0, 1.0, 0.5, 0.0);
  expect_near(axis.n, {1.0, 0.0, 0.0}, 0.0, "axis");
  EXPECT_NEAR(axis.delta, 0.5, 1e-15);
}

TEST(ContactKinematics, PunchFacesByHand)
{
  const WallPartner below = face_below(0.9, 1.0, 0.0, 0.02);
  EXPECT_NEAR(below.delta, 0.1, 1e-15);
  expect_near(below.n, {0.0, 0.0, -1.0}, 0.0, "down into the lower punch");
  const WallPartner above = face_above(4.2, 1.0, 5.0, -0.03);
  EXPECT_NEAR(above.delta, 0.2, 1e-15);
  expect_near(above.n, {0.0, 0.0, 1.0}, 0.0, "up into the upper punch");
  // the upper punch comes down at 0.03 onto a particle at rest: closing at 0.03
  const ContactKinematics c = wall_kinematics(above, 1.0, {{0, 0, 0}, {0, 0, 0}});
  EXPECT_NEAR(c.vn, 0.03, 1e-16);
  expect_near(c.vt, {0, 0, 0}, 0.0, "no slip");
  // a spinning particle on the lower face: the contact point moves at w x (l n)
  const BodyMotion        spin{{0.01, 0, 0}, {0, 5.0, 0}};
  const ContactKinematics s = wall_kinematics(below, 1.0, spin);
  EXPECT_NEAR(s.l_i, 0.9, 1e-15);
  // w x (l n) = (0, 5, 0) x (0, 0, -0.9) = (-4.5, 0, 0); minus the face's 0.02 along z
  EXPECT_NEAR(s.vn, 0.02, 1e-16) << "the face rises against the particle";
  expect_near(s.vt, {0.01 - 4.5, 0.0, 0.0}, 1e-15, "slip of the contact point");
}

TEST(ContactKinematics, WallIsThePairWithAnInfinitePartner)
{
  // a particle on the lower face against the same particle on a sphere of
  // radius 1e6 r below it, moving with the face
  const double r = 2e-6, delta = 1e-8, v_face = 3e-4;
  const BodyMotion b{{1e-3, -2e-3, -5e-4}, {200.0, 300.0, -100.0}};
  const WallPartner       w  = face_below(r - delta, r, 0.0, v_face);
  const ContactKinematics cw = wall_kinematics(w, r, b);
  const double            R  = 1e6 * r;
  const PairSeparation    s  = pair_separation({0, 0, r - delta}, r, {0, 0, -R}, R);
  const ContactKinematics cp = pair_kinematics(s, r, R, b, {{0, 0, v_face}, {0, 0, 0}});
  expect_near(cp.n, cw.n, 1e-15, "normal");
  EXPECT_NEAR(cp.delta, cw.delta, 1e-15);
  EXPECT_NEAR(cp.l_i, cw.l_i, 1e-6 * r);
  EXPECT_NEAR(cp.vn, cw.vn, 1e-12);
  expect_near(cp.vt, cw.vt, 1e-9, "v_t");
}

TEST(Vec3d, RotationIntoTheTangentPlaneKeepsTheLength)
{
  const Vec3d n{0.0, 0.6, 0.8};
  const Vec3d s{1.0, 2.0, -0.5};
  const Vec3d p = rotate_into_tangent_plane(s, n);
  EXPECT_NEAR(dot(p, n), 0.0, 1e-15);
  EXPECT_NEAR(dot(p, p), dot(s, s), 1e-14);
  const Vec3d zero = rotate_into_tangent_plane(scaled(n, 3.0), n);
  expect_near(zero, {0, 0, 0}, 1e-15, "a vector along n has no tangential direction");
}
