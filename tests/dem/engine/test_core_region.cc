// The lens geometry and the core solid fraction against closed forms.

#include "dem/contact/lens_geometry.h"
#include "dem/engine/core_region.h"
#include "dem/engine/dem_system.h"
#include "dem_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace hotpress::dem;

namespace
{
  /// Lens of two spheres, closed form:
  /// V = pi (r1 + r2 - d)^2 (d^2 + 2 d (r1 + r2) - 3 (r1 - r2)^2) / (12 d).
  double lens_closed_form(const double r1, const double r2, const double d)
  {
    const double s = r1 + r2 - d;
    return M_PI * s * s * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
  }

  /// |B ∩ C| by a fine midpoint rule in z of the exact slice area (reference).
  double sphere_in_core_reference(const CoreRegion &c, double x, double y, double z, double r)
  {
    const int    n  = 200000;
    const double za = std::max(z - r, c.z_min), zb = std::min(z + r, c.z_max);
    if (!(za < zb))
      return 0.0;
    const double h = (zb - za) / n, d = std::hypot(x, y);
    double       v = 0.0;
    for (int k = 0; k < n; ++k)
      {
        const double t   = za + (k + 0.5) * h;
        const double rho = std::sqrt(std::max(0.0, r * r - (t - z) * (t - z)));
        v += h * circle_intersection_area(c.radius, rho, d);
      }
    return v;
  }

  /// Part of a cap with its axis along +z (sphere centre z_s, plane at z_s + l)
  /// above the height z0: the integral of pi (r^2 - t^2) over t >= max(l, z0 - z_s).
  double cap_above(const double z_s, const double r, const double l, const double z0)
  {
    const double a = std::max(l, z0 - z_s);
    if (!(a < r))
      return 0.0;
    return M_PI * (r * r * (r - a) - (r * r * r - a * a * a) / 3.0);
  }
} // namespace

TEST(LensGeometry, LensAndCapsMatchTheClosedForm)
{
  for (const auto &[r1, r2] : {std::pair{1.0, 1.0}, {1.0, 0.4}, {3.0, 1.2}})
    for (const double f : {0.999, 0.95, 0.8, 0.6})
      {
        const double d = f * (r1 + r2);
        if (d <= std::fabs(r1 - r2))
          continue;
        const Lens L = lens(r1, r2, d);
        EXPECT_NEAR(L.volume(), lens_closed_form(r1, r2, d), 1e-12 * sphere_volume(r1));
        // the radical plane: both spheres meet the intersection circle
        EXPECT_NEAR(L.l_i + L.l_j, d, 1e-14);
        EXPECT_NEAR(L.a * L.a + L.l_i * L.l_i, r1 * r1, 1e-12);
        EXPECT_NEAR(L.a * L.a + L.l_j * L.l_j, r2 * r2, 1e-12);
        // d(cap_i)/d(r_i) against a central difference
        const double h  = 1e-6 * r1;
        const double fd = (lens(r1 + h, r2, d).cap_i - lens(r1 - h, r2, d).cap_i) / (2.0 * h);
        EXPECT_NEAR(L.dcap_i_dri(r1, d), fd, 1e-6 * std::fabs(fd) + 1e-12);
      }
  // equal spheres: V = pi (4 r + d)(2 r - d)^2 / 12
  EXPECT_NEAR(lens(1.0, 1.0, 1.5).volume(), M_PI * 5.5 * 0.25 / 12.0, 1e-14);
}

TEST(LensGeometry, DegenerateCasesAreClamped)
{
  EXPECT_EQ(lens(1.0, 1.0, 2.0).volume(), 0.0);
  EXPECT_EQ(lens(1.0, 1.0, 3.0).volume(), 0.0);
  // the small sphere inside the large one is all cap
  const Lens L = lens(2.0, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(L.cap_j, sphere_volume(0.5));
  EXPECT_DOUBLE_EQ(L.cap_i, 0.0);
  const Lens M = lens(0.5, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(M.cap_i, sphere_volume(0.5));
  EXPECT_DOUBLE_EQ(cap_volume(1.0, 2.5), sphere_volume(1.0));
  EXPECT_DOUBLE_EQ(cap_volume(1.0, -0.1), 0.0);
}

TEST(CoreRegion, CircleIntersectionArea)
{
  EXPECT_DOUBLE_EQ(circle_intersection_area(1.0, 1.0, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(circle_intersection_area(2.0, 1.0, 0.5), M_PI);
  EXPECT_DOUBLE_EQ(circle_intersection_area(1.0, 3.0, 1.0), M_PI);
  // two unit circles at distance 1: 2 pi/3 - sqrt(3)/2
  EXPECT_NEAR(circle_intersection_area(1.0, 1.0, 1.0), 2.0 * M_PI / 3.0 - std::sqrt(3.0) / 2.0,
              1e-14);
  // continuity at the tangencies
  EXPECT_NEAR(circle_intersection_area(1.0, 0.5, 0.5 - 1e-12), M_PI * 0.25, 1e-10);
  EXPECT_NEAR(circle_intersection_area(1.0, 0.5, 1.5 - 1e-12), 0.0, 1e-10);
}

TEST(CoreRegion, SpheresAgainstClosedForms)
{
  const CoreRegion c{10.0, 0.0, 20.0};
  EXPECT_NEAR(c.volume(), M_PI * 100.0 * 20.0, 1e-9);
  // wholly inside, wholly outside
  EXPECT_NEAR(sphere_in_core(c, 1.0, 2.0, 10.0, 3.0), sphere_volume(3.0), 1e-12);
  EXPECT_EQ(sphere_in_core(c, 14.0, 0.0, 10.0, 3.0), 0.0);
  EXPECT_EQ(sphere_in_core(c, 0.0, 0.0, 25.0, 3.0), 0.0);
  // cut by the bottom plane only: the sphere less its cap below z = 0
  for (const double z : {-2.0, 0.0, 1.5})
    {
      const double h = 3.0 + z; // height of the part above z = 0
      EXPECT_NEAR(sphere_in_core(c, 0.0, 0.0, z, 3.0), cap_volume(3.0, h), 1e-12 * sphere_volume(3.0));
    }
  // on the axis, wider than the core: (4/3) pi [r^3 - (r^2 - R^2)^{3/2}]
  const CoreRegion thin{2.0, -10.0, 10.0};
  EXPECT_NEAR(sphere_in_core(thin, 0.0, 0.0, 0.0, 3.0),
              4.0 / 3.0 * M_PI * (27.0 - std::pow(9.0 - 4.0, 1.5)), 1e-9);
}

TEST(CoreRegion, SpheresCutByTheCylinderAreWithinAMillionthOfTheirVolume)
{
  const CoreRegion c{10.0, 0.0, 30.0};
  std::mt19937_64  rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 40; ++k)
    {
      const double r   = 0.5 + 4.5 * U(rng);
      const double rho = c.radius - r + 2.0 * r * U(rng); // the sphere crosses the wall
      const double phi = 2.0 * M_PI * U(rng);
      const double z   = -r + (30.0 + 2.0 * r) * U(rng);
      const double x = rho * std::cos(phi), y = rho * std::sin(phi);
      const double v = sphere_in_core(c, x, y, z, r);
      const double ref = sphere_in_core_reference(c, x, y, z, r);
      worst = std::max(worst, std::fabs(v - ref) / sphere_volume(r));
    }
  EXPECT_LT(worst, 1e-6);
  std::printf("sphere cut by the core: worst relative error %.2e of the sphere volume\n", worst);
}

TEST(CoreRegion, LensesAgainstClosedForms)
{
  const CoreRegion c{10.0, 0.0, 20.0};
  const double     r1 = 2.0, r2 = 1.5, d = 3.0;
  const double     V  = lens(r1, r2, d).volume();
  {
    const double a[3] = {0.0, 0.0, 8.0}, b[3] = {0.0, 0.0, 8.0 + d};
    EXPECT_NEAR(lens_in_core(c, a, r1, b, r2), V, 1e-12 * V); // wholly inside
    const double f[3] = {0.0, 0.0, 40.0}, g[3] = {0.0, 0.0, 40.0 + d};
    EXPECT_EQ(lens_in_core(c, f, r1, g, r2), 0.0);            // wholly outside
  }
  // the plane z = 0 through the axis of a lens lying along x: half of it, by symmetry
  {
    const double a[3] = {-1.0, 0.0, 0.0}, b[3] = {-1.0 + d, 0.0, 0.0};
    EXPECT_NEAR(lens_in_core(c, a, r1, b, r2), 0.5 * V, 1e-12 * V);
  }
  // the plane z = 0 across a lens lying along z: the caps above it
  double worst = 0.0;
  const Lens L = lens(r1, r2, d);
  for (const double zi : {-2.4, -2.0, -1.7, -1.3})
    {
      const double a[3] = {0.0, 0.0, zi}, b[3] = {0.0, 0.0, zi + d};
      // cap of i: axis +z from zi, plane at l_i; cap of j: axis -z from zi + d, plane at l_j
      const double exact = cap_above(zi, r1, L.l_i, 0.0) +
                           (L.cap_j - cap_above(-(zi + d), r2, L.l_j, 0.0)); // mirror of j's cap below 0
      const double v = lens_in_core(c, a, r1, b, r2);
      worst = std::max(worst, std::fabs(v - exact) / V);
    }
  EXPECT_LT(worst, 0.05);
  std::printf("lens cut across its axis: worst relative error %.2e of the lens volume\n", worst);
}

// Three spheres that share a volume, wholly inside the core: with the triple
// overlaps (the balance's third order) the solid volume is their union, which
// the lenses alone undercount by the shared volume (Monte Carlo reference).
TEST(CoreRegion, TheVolumeThreeSpheresShareIsCountedOnceWithTheTripleOverlaps)
{
  using namespace hotpress::dem::testing;
  const double r = 2e-6, side = 2.4e-6, z = 10e-6, rc = side / std::sqrt(3.0);
  const std::vector<Ball> balls = {{rc, 0.0, z, r}, {-0.5 * rc, 0.5 * side, z, r}, {-0.5 * rc, -0.5 * side, z, r}};
  auto solid = [&](const bool triples) {
    DemParameters p                  = DemParameters{};
    p.sintering.triple_overlaps      = triples;
    DemSystem s(make_specimen(balls, 12e-6, 0.0, 20e-6), hotpress::material::PowderMaterial{}, p);
    s.step(1e-15); // lists the contacts; moves nothing measurable
    const CoreRegion core = core_region(s, 1e-6);
    return core_solid_fraction(s, core);
  };
  // the union by Monte Carlo in the box about the three
  std::mt19937_64                        g(3);
  std::uniform_real_distribution<double> ux(-0.5 * rc - r, rc + r), uy(-0.5 * side - r, 0.5 * side + r),
    uz(z - r, z + r);
  const long n  = 4000000;
  long       in = 0;
  for (long k = 0; k < n; ++k)
    {
      const double x = ux(g), y = uy(g), t = uz(g);
      bool         hit = false;
      for (const Ball &b : balls)
        hit = hit || (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + (t - b.z) * (t - b.z) < r * r;
      in += hit;
    }
  const double box   = (1.5 * rc + 2.0 * r) * (side + 2.0 * r) * 2.0 * r;
  const double exact = box * double(in) / double(n), error = box * std::sqrt(double(in)) / double(n);
  const CoreSolidFraction three = solid(true), two = solid(false);
  EXPECT_EQ(three.triples_counted, 1u);
  EXPECT_NEAR(three.solid_volume, exact, 4.0 * error);
  EXPECT_LT(two.solid_volume, exact - 20.0 * error) << "the lenses alone subtract the shared volume twice";
}
