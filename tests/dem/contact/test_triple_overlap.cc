// The volume three spheres share and the area of one's surface inside the
// other two (dem/contact/triple_overlap.h) against closed forms, its own
// derivative and Monte Carlo.

#include "dem/contact/lens_geometry.h"
#include "dem/contact/triple_overlap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace hotpress::dem;

namespace
{
  /// |B_p ∩ B_j ∩ B_k| by Monte Carlo in sphere p's bounding box (p at the
  /// origin, j on the x axis, k in the x-y plane), and its standard error.
  std::pair<double, double> monte_carlo(const Triple &t, const long samples, const std::uint64_t seed)
  {
    const double xk = (t.d_pj * t.d_pj + t.d_pk * t.d_pk - t.d_jk * t.d_jk) / (2.0 * t.d_pj);
    const double yk = std::sqrt(t.d_pk * t.d_pk - xk * xk);
    std::mt19937_64                        g(seed);
    std::uniform_real_distribution<double> u(-t.r_p, t.r_p);
    long                                   in = 0;
    for (long n = 0; n < samples; ++n)
      {
        const double x = u(g), y = u(g), z = u(g);
        in += x * x + y * y + z * z < t.r_p * t.r_p &&
              (x - t.d_pj) * (x - t.d_pj) + y * y + z * z < t.r_j * t.r_j &&
              (x - xk) * (x - xk) + (y - yk) * (y - yk) + z * z < t.r_k * t.r_k;
      }
    const double box = 8.0 * t.r_p * t.r_p * t.r_p;
    return {box * double(in) / double(samples), box * std::sqrt(double(in)) / double(samples)};
  }
} // namespace

TEST(TripleOverlap, CapIntersectionAreaAgainstClosedForms)
{
  const double c = std::cos(0.6); // caps of angular radius 0.6
  EXPECT_EQ(cap_intersection_area(c, c, std::cos(1.3)), 0.0) << "apart";
  EXPECT_NEAR(cap_intersection_area(c, std::cos(1.0), std::cos(0.3)), 2.0 * M_PI * (1.0 - c), 1e-14)
    << "the smaller inside the larger";
  EXPECT_NEAR(cap_intersection_area(-1.0, c, 0.2), 2.0 * M_PI * (1.0 - c), 1e-14) << "one cap the sphere";
  for (const double g : {0.2, 1.0, 2.5}) // two hemispheres: a lune of angle pi - g
    EXPECT_NEAR(cap_intersection_area(0.0, 0.0, std::cos(g)), 2.0 * (M_PI - g), 1e-7) << g; // (acos_approx: 2.2e-8 rad)
  // two equal caps just apart meet in a sliver; just inside each other, nearly the cap
  EXPECT_LT(cap_intersection_area(c, c, std::cos(1.2 - 1e-6)), 1e-6);
  EXPECT_NEAR(cap_intersection_area(c, c, std::cos(1e-6)), 2.0 * M_PI * (1.0 - c), 1e-5);
}

TEST(TripleOverlap, VolumeAgainstClosedForms)
{
  // sphere k holds the whole lens of p and j: T is that lens
  const Triple in{1.0, 1.0, 3.0, 1.5, 1.0, 1.0};
  const double L = lens(1.0, 1.0, 1.5).volume();
  // (8 Gauss-Legendre points: 3e-9 here; a median 4e-9 and at most 5e-4 of
  // the volume over 8 000 random triples against 64 points)
  EXPECT_NEAR(in.volume(), L, 1e-8 * L);
  EXPECT_NEAR(in.shared_volume(), L, 1e-8 * L);
  // k apart from the lens of p and j, though it overlaps each of them
  const Triple apart{1.0, 1.0, 1.0, 1.9, 1.9, 1.9};
  EXPECT_EQ(apart.volume(), 0.0);
  EXPECT_FALSE(apart.caps_meet());
  // the same value seen from each sphere; dT/dr_p = area_p
  const Triple t{1.0, 0.5, 1.5, 1.2, 1.9, 1.8};
  const Triple from_j{t.r_j, t.r_p, t.r_k, t.d_pj, t.d_jk, t.d_pk};
  const Triple from_k{t.r_k, t.r_p, t.r_j, t.d_pk, t.d_jk, t.d_pj};
  EXPECT_NEAR(from_j.volume(), t.volume(), 1e-4 * t.volume());
  EXPECT_NEAR(from_k.volume(), t.volume(), 1e-4 * t.volume());
  const double h = 1e-6;
  Triple       up = t, down = t;
  up.r_p += h, down.r_p -= h;
  EXPECT_NEAR((up.volume() - down.volume()) / (2.0 * h), t.area_p(), 1e-5 * t.area_p());
}

TEST(TripleOverlap, VolumeAgainstMonteCarlo)
{
  for (const Triple t : {Triple{1.0, 1.0, 1.0, 1.6, 1.6, 1.6}, Triple{1.0, 0.5, 1.5, 1.2, 1.9, 1.8},
                         Triple{1.0, 2.0, 0.7, 2.5, 1.4, 2.2}, Triple{0.5, 2.0, 2.0, 2.1, 2.1, 1.0}})
    {
      const auto [mc, error] = monte_carlo(t, 4000000, 7);
      EXPECT_NEAR(t.volume(), mc, 4.0 * error) << t.r_p << " " << t.r_j << " " << t.r_k;
      EXPECT_GT(mc, 0.0);
    }
}

TEST(TripleOverlap, ApproximateArccosWithinItsBound)
{
  double worst = 0.0;
  for (int k = 0; k <= 200000; ++k)
    {
      const double x = -1.0 + 1e-5 * k;
      worst          = std::max(worst, std::fabs(acos_approx(x) - std::acos(x)));
    }
  EXPECT_LT(worst, 2.5e-8);
  EXPECT_GT(worst, 1e-9) << "an approximation (if this fails, the bound in the header is stale)";
}
