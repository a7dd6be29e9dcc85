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
      const double a = hotpress::dem::cbrt_nonnegative(x), b = std::cbrt(x);
      worst = std::max(worst, std::fabs(a - b) / b);
    }
  EXPECT_LT(worst, 1e-15); // a few ulp
  double worst_fast = 0.0;
  for (int k = 0; k < 200000; ++k)
    {
      const double x = std::pow(10.0, -300.0 + 600.0 * rng.uniform()) * (1.0 + rng.uniform());
      worst_fast = std::max(worst_fast, std::fabs(hotpress::dem::cbrt_fast(x) - std::cbrt(x)) / std::cbrt(x));
    }
  EXPECT_LT(worst_fast, 2e-15); // the division-free Newton steps reach full precision
  EXPECT_EQ(hotpress::dem::cbrt_nonnegative(0.0), 0.0);
  EXPECT_EQ(hotpress::dem::cbrt_nonnegative(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(hotpress::dem::cbrt_nonnegative(27.0), 3.0);
}
