#pragma once
// Elementary functions for the force loop where the C library is too slow.
// Each is exact to a few ulp and tested against the library function
// (tests/dem/contact/test_fast_math.cc).

#include <cstdint>
#include <cstring>

namespace hotpress::dem
{
  /// Cube root of x >= 0, without a division. glibc's cbrt goes through
  /// frexp/scalbn and was a third of the run time of the sintering stage
  /// (the inverse of the Hertz spring, MaxwellSintering::spring_overlap);
  /// the Halley steps that replaced it divided twice per call. Now: the
  /// inverse cube root y = x^(-1/3) from the exponent bits (K - bits/3,
  /// K = 0x553ef1a9fbe76c00: 3.4 % error at most), four Newton steps
  /// y <- y (4/3 - (x/3) y^3) (quadratic: 3.4e-2 -> 3.5e-3 -> 3.7e-5 ->
  /// 4e-9 -> 1e-16), then cbrt(x) = x y^2: relative error <= 1e-15 over
  /// 1e-300..1e300 (tests/dem/contact/test_fast_math.cc). With the other
  /// divisions of the Maxwell update turned into products (and the
  /// time-step floor change of the same day) the bonded bench went from 221
  /// to 199 ns per particle-step (README.md, Speed).
  inline double cbrt_fast(const double x)
  {
    if (!(x > 0.0))
      return 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = std::uint64_t(0x553ef1a9fbe76c00) - bits / 3;
    double y;
    std::memcpy(&y, &bits, sizeof y);
    const double x3 = x * (1.0 / 3.0);
    for (int k = 0; k < 4; ++k)
      y *= 4.0 / 3.0 - x3 * (y * y * y);
    return x * y * y;
  }

  /// The same, with one more Newton step on the cube root itself (kept for
  /// callers that want the last ulp; it divides once).
  inline double cbrt_nonnegative(const double x)
  {
    if (!(x > 0.0))
      return 0.0;
    const double y = cbrt_fast(x);
    return y - (y * y * y - x) / (3.0 * y * y); // Newton
  }
} // namespace hotpress::dem
