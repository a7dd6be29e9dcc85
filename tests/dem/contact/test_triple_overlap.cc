// The volume three spheres share and the area of one's surface inside the
// other two (dem/contact/triple_overlap.h) against closed forms, its own
// derivative and Monte Carlo.

#include "dem/contact/lens_geometry.h"
#include "dem/contact/triple_overlap.h"

#include <gtest/gtest.h>

#include <algorithm>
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
    EXPECT_NEAR(cap_intersection_area(0.0, 0.0, std::cos(g)), 2.0 * (M_PI - g), 1e-7) << g; // (arccos: one rounding)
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
      Triple::Faces f{};
      ASSERT_TRUE(t.faces(f));
      EXPECT_NEAR(f.volume, mc, 4.0 * error) << "closed form";
      EXPECT_GT(mc, 0.0);
    }
}

TEST(TripleOverlap, ClosedFormAgainstTheQuadrature)
{
  // random triples of a packing (radii 0.5-1.5, each pair overlapping by up
  // to a quarter of its radii's sum): T and the faces' areas in closed form
  // against the 64-point quadrature and the Gauss-Bonnet areas of each view
  std::mt19937_64                        g(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int                                    generic = 0, tried = 0;
  while (generic < 3000)
    {
      Triple t{0.5 + u(g), 0.5 + u(g), 0.5 + u(g), 0.0, 0.0, 0.0};
      t.d_pj = (t.r_p + t.r_j) * (0.75 + 0.25 * u(g));
      t.d_pk = (t.r_p + t.r_k) * (0.75 + 0.25 * u(g));
      t.d_jk = (t.r_j + t.r_k) * (0.75 + 0.25 * u(g));
      if (t.d_jk >= t.d_pj + t.d_pk || t.d_pj >= t.d_jk + t.d_pk || t.d_pk >= t.d_pj + t.d_jk)
        continue;
      ++tried;
      Triple::Faces f{};
      if (!t.faces(f))
        continue;
      ++generic;
      // the quadrature from each view: its kinks (a cap inside the other)
      // cost one view or another up to 1e-6 of T; the median of the three
      auto quadrature = [](const Triple &v) {
        return v.unit_area(v.r_p) > 0.0
                 ? integrate_cosine<64>(v.nearest(), v.r_p, [&](const double x) { return x * x * v.unit_area(x); })
                 : 0.0;
      };
      double q[3] = {quadrature(t), quadrature(t.from_j()), quadrature(t.from_k())};
      std::sort(q, q + 3);
      const double r3 = t.r_p * t.r_p * t.r_p;
      ASSERT_NEAR(f.volume, q[1], 2e-6 * q[1] + 1e-12 * r3) << t.r_p << " " << t.r_j << " " << t.r_k << " " << t.d_pj
                                                           << " " << t.d_pk << " " << t.d_jk;
      const double scale = t.r_p * t.r_p;
      ASSERT_NEAR(f.area_p, t.area_p(), 1e-9 * t.area_p() + 1e-11 * scale);
      ASSERT_NEAR(f.area_j, t.from_j().area_p(), 1e-9 * f.area_j + 1e-11 * scale);
      ASSERT_NEAR(f.area_k, t.from_k().area_p(), 1e-9 * f.area_k + 1e-11 * scale);
      EXPECT_EQ(t.shared_volume(), f.volume);
    }
  EXPECT_GT(tried, generic) << "some triples of the sample are not generic";
  // not generic: k holds the whole lens of p and j (the quadrature gives it),
  // and k apart from that lens
  Triple::Faces f{};
  EXPECT_FALSE((Triple{1.0, 1.0, 3.0, 1.5, 1.0, 1.0}.faces(f)));
  EXPECT_FALSE((Triple{1.0, 1.0, 1.0, 1.9, 1.9, 1.9}.faces(f)));
  // nearly collinear centres are left to the quadrature
  EXPECT_FALSE((Triple{1.0, 1.0, 1.0, 1.2, 2.4 - 1e-9, 1.2}.faces(f)));
}

