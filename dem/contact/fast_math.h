#pragma once
// Elementary functions for the force loop where the C library is too slow.
// Each is exact to a few ulp and tested against the library function
// (tests/dem/contact/test_fast_math.cc).

#include <cstdint>
#include <cstring>

namespace hotpress::dem
{
  /// Cube root of x >= 0. glibc's cbrt goes through frexp/scalbn and was a
  /// third of the run time of the sintering stage (the inverse of the Hertz
  /// spring, MaxwellSintering::spring_overlap). Initial guess from the
  /// exponent bits (fdlibm's constant B1 = 715094163, ~6 % error), then two
  /// Halley steps y <- y (y^3 + 2x)/(2 y^3 + x) (cubic convergence:
  /// 6e-2 -> 2e-4 -> 1e-11), then one Newton step to full precision.
  /// cbrt_fast() stops after the Halley steps (relative error < 1e-10);
  /// cbrt_nonnegative() adds the Newton step.
  inline double cbrt_fast(const double x)
  {
    if (!(x > 0.0))
      return 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = bits / 3 + (std::uint64_t(715094163) << 32);
    double y;
    std::memcpy(&y, &bits, sizeof y);
    for (int k = 0; k < 2; ++k)
      {
        const double y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
      }
    return y;
  }

  inline double cbrt_nonnegative(const double x)
  {
    if (!(x > 0.0))
      return 0.0;
    const double y = cbrt_fast(x);
    return y - (y * y * y - x) / (3.0 * y * y); // Newton
  }
} // namespace hotpress::dem
