#include "dem/contact/fast_math.h"
#include "dem/specimen/random.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(FastMath, CubeRootMatchesTheLibraryToAFewUlp)
{
  hotpress::dem::Random rng(17);
  double                worst = 0.0;
  for (int k = 0; k < 200000; ++k)
    {
      // magnitudes from 1e-300 to 1e300 (overlaps squared are ~1e-16..1e-12)
      const double x = std::pow(10.0, -300.0 + 600.0 * rng.uniform()) * (1.0 + rng.uniform());
      worst = std::max(worst, std::fabs(hotpress::dem::cbrt_fast(x) - std::cbrt(x)) / std::cbrt(x));
    }
  EXPECT_LT(worst, 2e-15); // the division-free Newton steps reach full precision
  EXPECT_EQ(hotpress::dem::cbrt_fast(0.0), 0.0);
  EXPECT_EQ(hotpress::dem::cbrt_fast(-1.0), 0.0);
  EXPECT_EQ(hotpress::dem::cbrt_fast(NAN), 0.0);
  EXPECT_NEAR(hotpress::dem::cbrt_fast(27.0), 3.0, 4.0 * 3.0 * 2.2e-16);
}

TEST(FastMath, OneMinusExpMatchesExpm1ToAnUlp)
{
  hotpress::dem::Random rng(23);
  double                worst = 0.0;
  for (int k = 0; k < 200000; ++k)
    {
      // dt/tau from 1e-300 (a nearly rigid dashpot) to 700 (relaxed within the step)
      const double h = k % 4 == 0 ? 700.0 * rng.uniform() : std::pow(10.0, -300.0 + 302.8 * rng.uniform());
      const double exact = -std::expm1(-h);
      worst = std::max(worst, std::fabs(hotpress::dem::one_minus_exp_neg(h) - exact) / exact);
    }
  EXPECT_LT(worst, 4e-16);
  EXPECT_EQ(hotpress::dem::one_minus_exp_neg(0.0), 0.0);
  EXPECT_EQ(hotpress::dem::one_minus_exp_neg(INFINITY), 1.0); // a dashpot without viscosity
  EXPECT_EQ(hotpress::dem::one_minus_exp_neg(800.0), 1.0);
  EXPECT_EQ(hotpress::dem::one_minus_exp_neg(1e-20), 1e-20); // no cancellation
}

TEST(FastMath, ArccosMatchesTheLibraryToARounding)
{
  double worst = 0.0;
  for (int k = 0; k <= 2000000; ++k)
    {
      const double x = -1.0 + 1e-6 * k;
      worst          = std::max(worst, std::fabs(hotpress::dem::arccos(x) - std::acos(x)));
    }
  hotpress::dem::Random rng(29);
  for (int k = 0; k < 200000; ++k) // near the ends, where arccos behaves as sqrt(1 - |x|)
    {
      const double x = (k % 2 ? 1.0 : -1.0) * (1.0 - std::pow(10.0, -16.0 * rng.uniform()));
      worst          = std::max(worst, std::fabs(hotpress::dem::arccos(x) - std::acos(x)));
    }
  EXPECT_LE(worst, 4.5e-16); // one rounding of pi
  EXPECT_EQ(hotpress::dem::arccos(1.0), 0.0);
  EXPECT_NEAR(hotpress::dem::arccos(-1.0), M_PI, 4.5e-16);
  EXPECT_NEAR(hotpress::dem::arccos(0.0), 0.5 * M_PI, 2.3e-16);
  EXPECT_NEAR(hotpress::dem::arccos(0.5), M_PI / 3.0, 2.3e-16); // (the switch of the two forms)
}
